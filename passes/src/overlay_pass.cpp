#include "pace/passes/overlay_pass.hpp"

#include <string>

#include <stb_easy_font.h>


namespace pace {

result<std::unique_ptr<overlay_pass>> overlay_pass::create(backend& b, std::string name, std::uint32_t max_quads) {
    max_quads = std::max(1u, max_quads);
    // Two triangles per quad, in stb_easy_font's vertex order.
    std::vector<std::uint32_t> indices;
    indices.reserve(std::size_t(max_quads) * 6);
    for (std::uint32_t q = 0; q < max_quads; ++q)
        for (std::uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) indices.push_back(q * 4 + k);
    auto quads = pass_drawable::create(
        b, {.pipeline = {.name = name + ".pipeline",
                         .program = "hud",
                         .format = vertex_format::interleaved({{vertex_semantic::position, vertex_type::float3},
                                                               {vertex_semantic::color, vertex_type::unorm8x4}}),
                         .instance_inputs = instance_input::transform,
                         .cull = cull_mode::none,
                         .depth_test = false,
                         .depth_write = false,
                         .blend = blend_mode::alpha},
            .vertices = {.name = name + ".vertices", .kind = buffer_kind::vertex, .usage = buffer_usage::dynamic_discardable,
                         .size = std::size_t(max_quads) * 4 * sizeof(vertex)},
            .indices = {.name = name + ".indices", .kind = buffer_kind::index, .usage = buffer_usage::static_write_only,
                        .initial_data = std::as_bytes(std::span(indices))}});
    if (!quads) return quads.err();
    return std::unique_ptr<overlay_pass>(new overlay_pass(std::move(name), max_quads, std::move(*quads)));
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
    // Outside the pass: this frame's quads into the ring, and the one (identity) instance.
    s.update_buffer({.buffer = quads_.vertices(), .offset = 0, .data = s.add_data(std::as_bytes(std::span(vertices_)))});
    const glm::mat4 identity(1.0f);
    write_instances(s, ctx, std::span(&identity, 1));
    const glm::uvec2 size = extent(ctx);
    const float w = float(size.x), h = float(size.y);
    s.begin_pass({.target = target, .clear_flags = 0, .label = s.add_text(name())});
    s.set_viewport({.x = 0, .y = 0, .width = std::int32_t(w), .height = std::int32_t(h)});
    // Pixels from the top-left: y = 0 is the top of the picture (the last row in memory order).
    camera pixels;
    pixels.set_orthographic(0.0f, w, h, 0.0f, -1.0f, 1.0f);
    set_pass_camera(s, pixels, glm::vec4(0.0f, 0.0f, w, h));
    quads_.draw(s, ctx, quads() * 6, 1);
    s.end_pass({});
}

}  // namespace pace
