#include "pace/passes/default_pass.hpp"

#include "pace/passes/pass_drawable.hpp"

namespace pace {

std::uint32_t default_pass::prepare(frame_context& ctx) {
    const bool whole = viewport.z == 0 || viewport.w == 0;
    if (scissor.z > 0 && scissor.w > 0) {
        const glm::ivec4 vp = whole ? glm::ivec4(0, 0, extent(ctx)) : viewport;
        queue_.set_cull_columns(2.0f * float(scissor.x - vp.x) / float(vp.z) - 1.0f,
                                2.0f * float(scissor.x + scissor.z - vp.x) / float(vp.z) - 1.0f);
    } else {
        queue_.set_cull_columns(-1.0f, 1.0f);
    }
    return queue_.prepare(ctx, camera, contexts, float(whole ? extent(ctx).y : std::uint32_t(viewport.w)));
}

void default_pass::encode(frame_context& ctx) {
    const bool whole = viewport.z == 0 || viewport.w == 0;
    const glm::ivec4 vp = whole ? glm::ivec4(0, 0, extent(ctx)) : viewport;
    // Occlusion culling covers the whole target: its depth pyramid is the target's.
    const render_queue::occlusion_pass occlusion{.target = target, .extent = extent(ctx)};
    const bool scissored = scissor.z > 0 && scissor.w > 0;
    const bool occlude = ctx.occlusion && whole && !scissored && queue_.can_occlude(ctx);
    queue_.encode_instances(ctx, occlude ? &occlusion : nullptr);
    command_stream& s = ctx.stream;
    s.begin_pass({.target = target,
                  .clear_flags = clear_flags,
                  .clear_color = clear_color,
                  .clear_depth = clear_depth,
                  .label = s.add_text(name())});
    s.set_viewport({.x = vp.x, .y = vp.y, .width = vp.z, .height = vp.w});
    if (scissored) s.set_scissor({.enabled = 1, .x = scissor.x, .y = scissor.y, .width = scissor.z, .height = scissor.w});
    set_pass_camera(s, camera, glm::vec4(vp), ctx.time);
    queue_.encode_draws(ctx);
    if (scissored) s.set_scissor({.enabled = 0});
    s.end_pass({});
    if (!occlude) return;
    // The late draws: what the early ones left visible, over the same colour and depth.
    queue_.cull_late(ctx);
    s.begin_pass({.target = target, .clear_flags = 0, .label = s.add_text(name() + " (late)")});
    s.set_viewport({.x = vp.x, .y = vp.y, .width = vp.z, .height = vp.w});
    set_pass_camera(s, camera, glm::vec4(vp), ctx.time);
    queue_.encode_late_draws(ctx);
    s.end_pass({});
}

}  // namespace pace
