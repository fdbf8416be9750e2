#include "pace/passes/clear_pass.hpp"

namespace pace {

void clear_pass::encode(frame_context& ctx) {
    command_stream& s = ctx.stream;
    s.begin_pass({.target = target,
                  .clear_flags = clear_flags,
                  .clear_color = clear_color,
                  .clear_depth = clear_depth,
                  .label = s.add_text(name())});
    s.end_pass({});
}

}  // namespace pace
