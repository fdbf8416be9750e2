/// \file
/// The debug pass: the bounding sphere of every instance the followed camera sees, drawn as a
/// wire cube around the sphere over the scene (lines, depth-tested against what the world drew,
/// not written), so culling can be checked by eye. Off in the showcase until asked for.
#pragma once

#include <memory>
#include <vector>

#include "pace/device/backend.hpp"
#include "pace/frame/camera.hpp"
#include "pace/passes/pass_drawable.hpp"
#include "pace/frame/render_pass.hpp"

namespace pace {

/// A pass that draws the bounding boxes of what the frame draws, as lines.
class debug_bounds_pass final : public render_pass {
public:
    static constexpr glm::vec4 default_color{1.0f, 0.9f, 0.1f, 1.0f};  ///< The wire boxes' colour by default.

    /// Creates the wire cube and its pipeline on `b`, which must outlive the pass.
    static result<std::unique_ptr<debug_bounds_pass>> create(backend& b, const camera& follows,
                                                             glm::vec4 color = default_color,
                                                             std::string name = "debug_bounds");

    render_target_handle target;  ///< {} = the default target: draw over the world's pass

    std::uint32_t prepare(frame_context& ctx) override;
    void encode(frame_context& ctx) override;
    queue_stats stats() const override { return {.visible_transforms = 0, .jobs = 0, .batches = boxes_.empty() ? 0u : 1u}; }
    /// Boxes drawn in the latest frame.
    std::uint32_t boxes() const { return std::uint32_t(boxes_.size()); }

private:
    debug_bounds_pass(std::string name, const camera& follows, pass_drawable cube)
        : render_pass(std::move(name)), follows_(follows), cube_(std::move(cube)) {}

    const camera& follows_;
    pass_drawable cube_;
    std::vector<glm::mat4> boxes_;  ///< this frame's: the unit cube moved and scaled onto each sphere
};

}  // namespace pace
