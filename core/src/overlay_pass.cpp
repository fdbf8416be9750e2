#include "pace/overlay_pass.hpp"

#include <string>

#include <stb_easy_font.h>

#include "pace/pass_constants.hpp"

namespace pace {

result<std::unique_ptr<overlay_pass>> overlay_pass::create(backend& b, std::string name, std::uint32_t max_quads) {
    std::unique_ptr<overlay_pass> p(new overlay_pass(b, std::move(name), std::max(1u, max_quads)));
    const vertex_format format = vertex_format::interleaved(
        {{vertex_semantic::position, vertex_type::float3}, {vertex_semantic::color, vertex_type::unorm8x4}});
    auto pipeline = b.create_pipeline({.name = p->name() + ".pipeline",
                                       .program = "hud",
                                       .format = format,
                                       .cull = cull_mode::none,
                                       .depth_test = false,
                                       .depth_write = false,
                                       .blend = blend_mode::alpha});
    if (!pipeline) return pipeline.err();
    p->pipeline_ = *pipeline;
    auto ring = b.create_buffer({.name = p->name() + ".vertices", .kind = buffer_kind::vertex,
                                 .usage = buffer_usage::dynamic_discardable,
                                 .size = std::size_t(p->max_quads_) * 4 * sizeof(vertex)});
    if (!ring) return ring.err();
    p->vertex_ring_ = *ring;
    // Two triangles per quad, in stb_easy_font's vertex order.
    std::vector<std::uint32_t> indices;
    indices.reserve(std::size_t(p->max_quads_) * 6);
    for (std::uint32_t q = 0; q < p->max_quads_; ++q)
        for (std::uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) indices.push_back(q * 4 + k);
    auto ib = b.create_buffer({.name = p->name() + ".indices", .kind = buffer_kind::index, .usage = buffer_usage::static_write_only,
                               .size = indices.size() * 4, .initial_data = std::as_bytes(std::span(indices))});
    if (!ib) return ib.err();
    p->indices_ = *ib;
    return p;
}

overlay_pass::~overlay_pass() {
    if (indices_.valid()) (void)backend_.destroy(indices_);
    if (vertex_ring_.valid()) (void)backend_.destroy(vertex_ring_);
    if (pipeline_.valid()) (void)backend_.destroy(pipeline_);
}

void overlay_pass::clear() { vertices_.clear(); }

glm::vec2 overlay_pass::text_size(std::string_view text, float scale) {
    std::string copy(text);
    return glm::vec2(float(stb_easy_font_width(copy.data())), float(stb_easy_font_height(copy.data()))) * scale;
}

void overlay_pass::add_text(glm::vec2 at, std::string_view text, glm::u8vec4 color, float scale) {
    if (text.empty() || quads() >= max_quads_) return;
    std::string copy(text);  // stb_easy_font takes a mutable string
    std::vector<vertex> quads_out(std::size_t(max_quads_ - quads()) * 4);
    unsigned char rgba[4] = {color.r, color.g, color.b, color.a};
    const int n = stb_easy_font_print(0.0f, 0.0f, copy.data(), rgba, quads_out.data(), int(quads_out.size() * sizeof(vertex)));
    for (int i = 0; i < n * 4; ++i) {
        vertex v = quads_out[std::size_t(i)];
        v.x = at.x + v.x * scale;
        v.y = at.y + v.y * scale;
        vertices_.push_back(v);
    }
}

void overlay_pass::add_rect(glm::vec2 from, glm::vec2 to, glm::u8vec4 color) {
    if (quads() >= max_quads_) return;
    for (glm::vec2 p : {from, glm::vec2(to.x, from.y), to, glm::vec2(from.x, to.y)})
        vertices_.push_back({p.x, p.y, 0.0f, {color.r, color.g, color.b, color.a}});
}

std::uint32_t overlay_pass::prepare(frame_context&) { return vertices_.empty() ? 0 : 1; }

void overlay_pass::encode(frame_context& ctx) {
    if (vertices_.empty()) return;
    command_stream& s = ctx.stream;
    // Outside the pass: this frame's quads into the ring, and the one (unused) instance.
    s.update_buffer({.buffer = vertex_ring_, .offset = 0, .data = s.add_data(std::as_bytes(std::span(vertices_)))});
    const glm::mat4 identity(1.0f);
    s.update_buffer({.buffer = ctx.instance_buffer,
                     .offset = std::uint64_t(ctx.first_instance) * sizeof(glm::mat4),
                     .data = s.add_data(std::as_bytes(std::span(&identity, 1)))});
    const float w = float(size.x ? size.x : ctx.target_width), h = float(size.y ? size.y : ctx.target_height);
    s.begin_pass({.target = target, .clear_flags = 0, .label = s.add_text(name())});
    s.set_viewport({.x = 0, .y = 0, .width = std::int32_t(w), .height = std::int32_t(h)});
    // Pixels from the top-left: y = 0 is the top of the picture (the last row in memory order).
    const glm::mat4 projection = glm::ortho(0.0f, w, h, 0.0f, -1.0f, 1.0f);
    const pass_constants constants{glm::mat4(1.0f), projection, projection, glm::vec4(0.0f), glm::vec4(0.0f, 0.0f, w, h)};
    s.set_pass_constants({.data = s.add_data(std::as_bytes(std::span(&constants, 1)))});
    s.bind_pipeline({.pipeline = pipeline_});
    s.bind_vertex_buffer({.stream = 0, .buffer = vertex_ring_, .offset = 0});
    s.bind_index_buffer({.buffer = indices_, .offset = 0, .format = std::uint32_t(index_type::u32)});
    s.bind_instances({.buffer = ctx.instance_buffer, .offset = 0});
    s.draw_indexed({.index_count = quads() * 6, .first_index = 0, .base_vertex = 0, .instance_count = 1,
                    .first_instance = ctx.first_instance});
    s.end_pass({});
}

}  // namespace pace
