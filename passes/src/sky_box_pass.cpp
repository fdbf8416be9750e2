#include "pace/passes/sky_box_pass.hpp"

#include <array>


namespace pace {

namespace {

// A cube around the origin; the faces are seen from inside, so the pipeline culls nothing.
constexpr std::array<glm::vec3, 8> cube_corners = {{{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                                    {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}}};
constexpr std::array<std::uint32_t, 36> cube_indices = {0, 1, 2, 0, 2, 3, 4, 6, 5, 4, 7, 6, 0, 4, 5, 0, 5, 1,
                                                        3, 2, 6, 3, 6, 7, 0, 3, 7, 0, 7, 4, 1, 5, 6, 1, 6, 2};

}  // namespace

result<std::unique_ptr<sky_box_pass>> sky_box_pass::create(backend& b, const camera& follows, const colors& c,
                                                           std::string name) {
    parameter_block_desc colours{.name = name + ".colors"};
    colours.set_constants(c);
    auto cube = pass_drawable::create(
        b, {.pipeline = {.name = name + ".pipeline",
                         .program = "sky",
                         .format = vertex_format::interleaved({{vertex_semantic::position, vertex_type::float3}}),
                         .instance_inputs = instance_input::transform,
                         .cull = cull_mode::none,
                         .depth_test = false,
                         .depth_write = false},
            .vertices = {.name = name + ".cube", .kind = buffer_kind::vertex, .usage = buffer_usage::static_write_only,
                         .initial_data = std::as_bytes(std::span(cube_corners))},
            .indices = {.name = name + ".cube_indices", .kind = buffer_kind::index, .usage = buffer_usage::static_write_only,
                        .initial_data = std::as_bytes(std::span(cube_indices))},
            .parameters = colours});
    if (!cube) return cube.err();
    return std::unique_ptr<sky_box_pass>(new sky_box_pass(std::move(name), follows, std::move(*cube)));
}

std::uint32_t sky_box_pass::prepare(frame_context&) { return 1; }

void sky_box_pass::encode(frame_context& ctx) {
    command_stream& s = ctx.stream;
    const glm::mat4 identity(1.0f);
    write_instances(s, ctx, std::span(&identity, 1));
    s.begin_pass({.target = target, .clear_flags = clear_flags, .clear_depth = clear_depth, .label = s.add_text(name())});
    const glm::uvec2 size = extent(ctx);
    s.set_viewport({.x = 0, .y = 0, .width = std::int32_t(size.x), .height = std::int32_t(size.y)});
    set_pass_camera(s, follows_.rotation_only(), glm::vec4(0.0f, 0.0f, float(size.x), float(size.y)));
    cube_.draw(s, ctx, std::uint32_t(cube_indices.size()), 1);
    s.end_pass({});
}

}  // namespace pace
