/// \file
/// A clear/composite pass: clears a target's colour and/or depth without drawing, e.g. the
/// depth clear between a sky box layer and the world.
#pragma once

#include "pace/base/math.hpp"
#include "pace/frame/render_pass.hpp"

namespace pace {

/// A pass that clears a target and draws nothing.
class clear_pass final : public render_pass {
public:
    /// A pass named `name` that clears its target.
    explicit clear_pass(std::string name = "clear") : render_pass(std::move(name)) {}

    render_target_handle target;  ///< {} = the default target
    std::uint32_t clear_flags = clear_color_bit | clear_depth_bit;  ///< what it clears: clear_color_bit, clear_depth_bit
    glm::vec4 clear_color{0.0f, 0.0f, 0.0f, 1.0f};  ///< the colour it clears to
    float clear_depth = 1.0f;  ///< the depth it clears to

    std::uint32_t prepare(frame_context&) override { return 0; }
    void encode(frame_context& ctx) override;
};

}  // namespace pace
