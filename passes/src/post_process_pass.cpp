#include "pace/passes/post_process_pass.hpp"

#include <array>

namespace pace {

result<std::unique_ptr<post_process_pass>> post_process_pass::create(backend& b, texture_handle source,
                                                                     const settings& s, std::string name) {
    if (!(s.exposure > 0.0f)) return make_error(log_code::invalid_argument, "post pass '" + name + "': exposure must be > 0");
    if (!(s.glow_step >= 1.0f)) return make_error(log_code::invalid_argument, "post pass '" + name + "': glow_step must be >= 1");
    auto make = [&](float mode) {
        parameter_block_desc params{.name = name + (mode != 0.0f ? ".settings" : ".copy"),
                                    .textures = {{source, {.filter = texture_filter::nearest, .repeat = false}}}};
        const glm::vec4 constants[2] = {{s.exposure, s.glow_strength, s.glow_threshold, s.glow_step}, {mode, 0, 0, 0}};
        params.set_constants(constants);
        return pass_drawable::create(
            b, {.pipeline = {.name = name + ".pipeline",
                             .program = "post",
                             .format = vertex_format::interleaved({{vertex_semantic::position, vertex_type::float3}}),
                             .instance_inputs = instance_input::transform,
                             .cull = cull_mode::none,
                             .depth_test = false,
                             .depth_write = false},
                .vertices = {.name = name + ".triangle", .kind = buffer_kind::vertex, .usage = buffer_usage::static_write_only,
                             .initial_data = std::as_bytes(std::span(fullscreen_corners))},
                .indices = {.name = name + ".indices", .kind = buffer_kind::index, .usage = buffer_usage::static_write_only,
                            .initial_data = std::as_bytes(std::span(fullscreen_indices))},
                .parameters = params});
    };
    auto effect = make(1.0f);
    if (!effect) return effect.err();
    auto copy = make(0.0f);
    if (!copy) return copy.err();
    return std::unique_ptr<post_process_pass>(new post_process_pass(std::move(name), std::move(*effect), std::move(*copy)));
}

std::uint32_t post_process_pass::prepare(frame_context&) { return 1; }

void post_process_pass::encode(frame_context& ctx) { draw(ctx, effect_); }
void post_process_pass::encode_disabled(frame_context& ctx) { draw(ctx, copy_); }

void post_process_pass::draw(frame_context& ctx, const pass_drawable& with) {
    command_stream& s = ctx.stream;
    const glm::mat4 identity(1.0f);
    write_instances(s, ctx, std::span(&identity, 1));
    // Every pixel is written, so nothing is cleared.
    s.begin_pass({.target = target, .clear_flags = 0, .label = s.add_text(name())});
    const glm::uvec2 size = extent(ctx);
    s.set_viewport({.x = 0, .y = 0, .width = std::int32_t(size.x), .height = std::int32_t(size.y)});
    set_pass_camera(s, camera{}, glm::vec4(0.0f, 0.0f, float(size.x), float(size.y)));
    with.draw(s, ctx, std::uint32_t(fullscreen_indices.size()), 1);
    s.end_pass({});
}

}  // namespace pace
