#include "pace/sky_box_pass.hpp"

#include <array>

#include "pace/pass_constants.hpp"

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
    std::unique_ptr<sky_box_pass> p(new sky_box_pass(b, follows, std::move(name)));
    auto pipeline = b.create_pipeline({.name = p->name() + ".pipeline",
                                       .program = "sky",
                                       .format = vertex_format::interleaved({{vertex_semantic::position, vertex_type::float3}}),
                                       .cull = cull_mode::none,
                                       .depth_test = false,
                                       .depth_write = false});
    if (!pipeline) return pipeline.err();
    p->pipeline_ = *pipeline;
    auto vb = b.create_buffer({.name = p->name() + ".cube", .kind = buffer_kind::vertex, .usage = buffer_usage::static_write_only,
                               .initial_data = std::as_bytes(std::span(cube_corners))});
    if (!vb) return vb.err();
    p->vertices_ = *vb;
    auto ib = b.create_buffer({.name = p->name() + ".cube_indices", .kind = buffer_kind::index,
                               .usage = buffer_usage::static_write_only, .initial_data = std::as_bytes(std::span(cube_indices))});
    if (!ib) return ib.err();
    p->indices_ = *ib;
    parameter_block_desc pd{.name = p->name() + ".colors"};
    pd.set_constants(c);
    auto block = b.create_parameter_block(pd);
    if (!block) return block.err();
    p->colors_ = *block;
    return p;
}

sky_box_pass::~sky_box_pass() {
    if (colors_.valid()) (void)backend_.destroy(colors_);
    if (indices_.valid()) (void)backend_.destroy(indices_);
    if (vertices_.valid()) (void)backend_.destroy(vertices_);
    if (pipeline_.valid()) (void)backend_.destroy(pipeline_);
}

std::uint32_t sky_box_pass::prepare(frame_context&) { return 1; }

void sky_box_pass::encode(frame_context& ctx) {
    command_stream& s = ctx.stream;
    const glm::mat4 identity(1.0f);
    s.update_buffer({.buffer = ctx.instance_buffer,
                     .offset = std::uint64_t(ctx.first_instance) * sizeof(glm::mat4),
                     .data = s.add_data(std::as_bytes(std::span(&identity, 1)))});
    s.begin_pass({.target = target, .clear_flags = clear_flags, .clear_depth = clear_depth, .label = s.add_text(name())});
    s.set_viewport({.x = 0, .y = 0, .width = std::int32_t(ctx.target_width), .height = std::int32_t(ctx.target_height)});
    const camera view = follows_.rotation_only();
    const pass_constants constants{view.view(), view.projection(), view.view_projection(), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f),
                                   glm::vec4(0.0f, 0.0f, float(ctx.target_width), float(ctx.target_height))};
    s.set_pass_constants({.data = s.add_data(std::as_bytes(std::span(&constants, 1)))});
    s.bind_pipeline({.pipeline = pipeline_});
    s.bind_vertex_buffer({.stream = 0, .buffer = vertices_, .offset = 0});
    s.bind_index_buffer({.buffer = indices_, .offset = 0, .format = std::uint32_t(index_type::u32)});
    s.bind_parameters({.parameters = colors_});
    s.bind_instances({.buffer = ctx.instance_buffer, .offset = 0});
    s.draw_indexed({.index_count = 36, .first_index = 0, .base_vertex = 0, .instance_count = 1,
                    .first_instance = ctx.first_instance});
    s.end_pass({});
}

}  // namespace pace
