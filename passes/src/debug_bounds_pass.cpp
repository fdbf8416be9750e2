#include "pace/passes/debug_bounds_pass.hpp"

#include <array>

#include "pace/frame/submission_list.hpp"

namespace pace {

namespace {

// The cube [-1, 1]^3 and its twelve edges as line pairs.
constexpr std::array<glm::vec3, 8> corners = {{{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                               {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}}};
constexpr std::array<std::uint32_t, 24> edges = {0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4, 0, 4, 1, 5, 2, 6, 3, 7};

}  // namespace

result<std::unique_ptr<debug_bounds_pass>> debug_bounds_pass::create(backend& b, const camera& follows, glm::vec4 color,
                                                                     std::string name) {
    parameter_block_desc colour{.name = name + ".color"};
    colour.set_constants(color);
    auto cube = pass_drawable::create(
        b, {.pipeline = {.name = name + ".pipeline",
                         .program = "flat_color",
                         .format = vertex_format::interleaved({{vertex_semantic::position, vertex_type::float3}}),
                         .primitive = primitive_type::lines,
                         .cull = cull_mode::none,
                         .depth_test = true,
                         .depth_write = false,
                         .depth_compare = compare_op::less_equal},
            .vertices = {.name = name + ".cube", .kind = buffer_kind::vertex, .usage = buffer_usage::static_write_only,
                         .initial_data = std::as_bytes(std::span(corners))},
            .indices = {.name = name + ".edges", .kind = buffer_kind::index, .usage = buffer_usage::static_write_only,
                        .initial_data = std::as_bytes(std::span(edges))},
            .parameters = colour});
    if (!cube) return cube.err();
    return std::unique_ptr<debug_bounds_pass>(new debug_bounds_pass(std::move(name), follows, std::move(*cube)));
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
    write_instances(s, ctx, boxes_);
    s.begin_pass({.target = target, .clear_flags = 0, .label = s.add_text(name())});
    const glm::uvec2 size = extent(ctx);
    s.set_viewport({.x = 0, .y = 0, .width = std::int32_t(size.x), .height = std::int32_t(size.y)});
    set_pass_camera(s, follows_, glm::vec4(0.0f, 0.0f, float(size.x), float(size.y)));
    cube_.draw(s, ctx, std::uint32_t(edges.size()), std::uint32_t(boxes_.size()));
    s.end_pass({});
}

}  // namespace pace
