#include "pace/passes/shadow_map_pass.hpp"

#include <cmath>

#include "pace/frame/material.hpp"
#include "pace/passes/pass_drawable.hpp"

namespace pace {

shadow_map_pass::shadow_map_pass(std::string name, backend& b, std::uint32_t size, const light& l)
    : render_pass(std::move(name)), backend_(b), size_(size), light_(l) {
    // An orthographic box around the region, looking along the light: eye two extents back, so
    // everything within the region (and up to one extent beyond it, towards the light) casts.
    const glm::vec3 dir = glm::normalize(l.direction);
    const glm::vec3 up = std::abs(dir.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    camera_.look_at(l.centre - dir * (2.0f * l.extent), l.centre, up);
    camera_.set_orthographic(-l.extent, l.extent, -l.extent, l.extent, 0.0f, 4.0f * l.extent);
    target_size = {size, size};
}

result<std::unique_ptr<shadow_map_pass>> shadow_map_pass::create(backend& b, std::uint32_t size, const light& l,
                                                                 std::string name) {
    if (size == 0 || size > 8192)
        return make_error(log_code::invalid_argument, "shadow map '" + name + "': size " + std::to_string(size) +
                                                          " (1 to 8192 texels)");
    if (!(l.extent > 0.0f) || glm::length(l.direction) == 0.0f)
        return make_error(log_code::invalid_argument, "shadow map '" + name + "': the light needs a direction and an extent");
    std::unique_ptr<shadow_map_pass> p(new shadow_map_pass(name, b, size, l));
    auto target = b.create_render_target(
        {.name = name + ".target", .width = size, .height = size, .has_color = false, .has_depth = true});
    if (!target) return target.err();
    p->target_ = *target;
    auto depth = b.target_depth_texture(*target);
    if (!depth) return depth.err();
    p->depth_ = *depth;
    return p;
}

shadow_map_pass::~shadow_map_pass() {
    if (target_.valid()) (void)backend_.destroy(target_);
}

float shadow_map_pass::depth_bias() const {
    // Depth spans 4 extents over 0..1; a texel spans 2 extents / size. Two texels at 45 degrees.
    const float texel = 2.0f * light_.extent / float(size_);
    return 2.0f * texel / (4.0f * light_.extent);
}

parameter_block_desc shadow_map_pass::receiver_parameters(std::string name, glm::vec4 color, float ambient,
                                                          texture_handle base_texture, const sampler_desc& base_sampler) const {
    parameter_block_desc d{.name = std::move(name),
                           .textures = {{depth_, {.filter = texture_filter::nearest, .repeat = false}},
                                        {base_texture, base_sampler}}};
    d.set_constants(receiver_constants{color, glm::vec4(towards_light(), ambient), light_view_projection(),
                                       glm::vec4(depth_bias(), 0.0f, 0.0f, 0.0f)});
    return d;
}

parameter_block_desc shadow_map_pass::unshadowed_parameters(std::string name, glm::vec3 towards_light, glm::vec4 color,
                                                            float ambient, texture_handle base_texture,
                                                            const sampler_desc& base_sampler) {
    glm::mat4 past_far(0.0f);  // clip = (0, 0, 2, 1): depth 2, beyond every map
    past_far[3] = glm::vec4(0.0f, 0.0f, 2.0f, 1.0f);
    parameter_block_desc d{.name = std::move(name), .textures = {{base_texture, {}}, {base_texture, base_sampler}}};
    d.set_constants(receiver_constants{color, glm::vec4(glm::normalize(towards_light), ambient), past_far, glm::vec4(0.0f)});
    return d;
}

std::uint32_t shadow_map_pass::prepare(frame_context& ctx) {
    return queue_.prepare(ctx, camera_, contexts, float(extent(ctx).y));
}

void shadow_map_pass::encode(frame_context& ctx) {
    queue_.encode_instances(ctx);
    command_stream& s = ctx.stream;
    s.begin_pass({.target = target_, .clear_flags = clear_depth_bit, .clear_depth = 1.0f, .label = s.add_text(name())});
    s.set_viewport({.x = 0, .y = 0, .width = std::int32_t(size_), .height = std::int32_t(size_)});
    set_pass_camera(s, camera_, glm::vec4(0.0f, 0.0f, float(size_), float(size_)), ctx.time);
    queue_.encode_draws(ctx);
    s.end_pass({});
}

void shadow_map_pass::encode_disabled(frame_context& ctx) {
    command_stream& s = ctx.stream;
    s.begin_pass({.target = target_, .clear_flags = clear_depth_bit, .clear_depth = 1.0f, .label = s.add_text(name())});
    s.end_pass({});
}

}  // namespace pace
