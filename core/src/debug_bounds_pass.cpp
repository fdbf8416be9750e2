#include "pace/debug_bounds_pass.hpp"

#include <array>

#include "pace/pass_constants.hpp"
#include "pace/submission_list.hpp"

namespace pace {

namespace {

// The cube [-1, 1]^3 and its twelve edges as line pairs.
constexpr std::array<glm::vec3, 8> corners = {{{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                               {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}}};
constexpr std::array<std::uint32_t, 24> edges = {0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4, 0, 4, 1, 5, 2, 6, 3, 7};

}  // namespace

result<std::unique_ptr<debug_bounds_pass>> debug_bounds_pass::create(backend& b, const camera& follows, glm::vec4 color,
                                                                     std::string name) {
    std::unique_ptr<debug_bounds_pass> p(new debug_bounds_pass(b, follows, std::move(name)));
    auto pipeline = b.create_pipeline({.name = p->name() + ".pipeline",
                                       .program = "flat_color",
                                       .format = vertex_format::interleaved({{vertex_semantic::position, vertex_type::float3}}),
                                       .primitive = primitive_type::lines,
                                       .cull = cull_mode::none,
                                       .depth_test = true,
                                       .depth_write = false,
                                       .depth_compare = compare_op::less_equal});
    if (!pipeline) return pipeline.err();
    p->pipeline_ = *pipeline;
    auto vb = b.create_buffer({.name = p->name() + ".cube", .kind = buffer_kind::vertex, .usage = buffer_usage::static_write_only,
                               .initial_data = std::as_bytes(std::span(corners))});
    if (!vb) return vb.err();
    p->vertices_ = *vb;
    auto ib = b.create_buffer({.name = p->name() + ".edges", .kind = buffer_kind::index, .usage = buffer_usage::static_write_only,
                               .initial_data = std::as_bytes(std::span(edges))});
    if (!ib) return ib.err();
    p->indices_ = *ib;
    parameter_block_desc pd{.name = p->name() + ".color"};
    pd.set_constants(color);
    auto block = b.create_parameter_block(pd);
    if (!block) return block.err();
    p->color_ = *block;
    return p;
}

debug_bounds_pass::~debug_bounds_pass() {
    if (color_.valid()) (void)backend_.destroy(color_);
    if (indices_.valid()) (void)backend_.destroy(indices_);
    if (vertices_.valid()) (void)backend_.destroy(vertices_);
    if (pipeline_.valid()) (void)backend_.destroy(pipeline_);
}

std::uint32_t debug_bounds_pass::prepare(frame_context& ctx) {
    // The spheres the camera sees, with the cull test the render queue uses. Serial: a debug view.
    boxes_.clear();
    const frustum f = follows_.get_frustum();
    for (const submission_list* list : ctx.lists) {
        const auto xs = list->sphere_x(), ys = list->sphere_y(), zs = list->sphere_z(), rs = list->sphere_r();
        for (std::size_t i = 0; i < xs.size(); ++i) {
            const glm::vec3 c{xs[i], ys[i], zs[i]};
            if (!f.intersects({c, rs[i]})) continue;
            boxes_.push_back(glm::translate(glm::mat4(1.0f), c) * glm::scale(glm::mat4(1.0f), glm::vec3(rs[i])));
        }
    }
    return std::uint32_t(boxes_.size());
}

void debug_bounds_pass::encode(frame_context& ctx) {
    if (boxes_.empty()) return;
    command_stream& s = ctx.stream;
    s.update_buffer({.buffer = ctx.instance_buffer,
                     .offset = std::uint64_t(ctx.first_instance) * sizeof(glm::mat4),
                     .data = s.add_data(std::as_bytes(std::span(boxes_)))});
    s.begin_pass({.target = target, .clear_flags = 0, .label = s.add_text(name())});
    s.set_viewport({.x = 0, .y = 0, .width = std::int32_t(ctx.target_width), .height = std::int32_t(ctx.target_height)});
    const pass_constants constants{follows_.view(), follows_.projection(), follows_.view_projection(),
                                   glm::vec4(follows_.position(), 1.0f),
                                   glm::vec4(0.0f, 0.0f, float(ctx.target_width), float(ctx.target_height))};
    s.set_pass_constants({.data = s.add_data(std::as_bytes(std::span(&constants, 1)))});
    s.bind_pipeline({.pipeline = pipeline_});
    s.bind_vertex_buffer({.stream = 0, .buffer = vertices_, .offset = 0});
    s.bind_index_buffer({.buffer = indices_, .offset = 0, .format = std::uint32_t(index_type::u32)});
    s.bind_parameters({.parameters = color_});
    s.bind_instances({.buffer = ctx.instance_buffer, .offset = 0});
    s.draw_indexed({.index_count = std::uint32_t(edges.size()), .first_index = 0, .base_vertex = 0,
                    .instance_count = std::uint32_t(boxes_.size()), .first_instance = ctx.first_instance});
    s.end_pass({});
}

}  // namespace pace
