#include "pace/default_pass.hpp"

#include "pace/submission_list.hpp"

namespace pace {

std::uint32_t default_pass::prepare(frame_context& ctx) {
    queue_.begin(ctx.pass_index, camera);
    for (std::uint32_t i = 0; i < ctx.lists.size(); ++i) queue_.insert_visible(*ctx.lists[i], i, ctx.prof);
    queue_.sort(ctx.prof);
    return queue_.instance_count();
}

void default_pass::encode(frame_context& ctx) {
    queue_.encode_instances(ctx);
    command_stream& s = ctx.stream;
    s.begin_pass({.target = target,
                  .clear_flags = clear_flags,
                  .clear_color = clear_color,
                  .clear_depth = clear_depth,
                  .label = s.add_text(name())});
    const bool whole = viewport.z == 0 || viewport.w == 0;
    s.set_viewport({.x = whole ? 0 : viewport.x,
                    .y = whole ? 0 : viewport.y,
                    .width = whole ? std::int32_t(ctx.target_width) : viewport.z,
                    .height = whole ? std::int32_t(ctx.target_height) : viewport.w});
    queue_.encode_draws(ctx);
    s.end_pass({});
}

}  // namespace pace
