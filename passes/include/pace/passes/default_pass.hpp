/// \file
/// The default pass: draws every submitted job its camera sees into a target.
#pragma once

#include "pace/frame/camera.hpp"
#include "pace/frame/material.hpp"
#include "pace/frame/render_pass.hpp"
#include "pace/frame/render_queue.hpp"

namespace pace {

/// The pass that draws the frame's jobs of its material contexts through a render queue.
class default_pass final : public render_pass {
public:
    /// A pass named `name`, drawing the world context into the default target.
    explicit default_pass(std::string name = "world") : render_pass(std::move(name)) {}

    pace::camera camera;  ///< what it sees the world from
    render_target_handle target;          ///< {} = the default target
    std::uint32_t clear_flags = clear_color_bit | clear_depth_bit;  ///< what it clears: clear_color_bit, clear_depth_bit
    glm::vec4 clear_color{0.0f, 0.0f, 0.0f, 1.0f};  ///< the colour it clears to
    float clear_depth = 1.0f;  ///< the depth it clears to
    glm::ivec4 viewport{0};  ///< x, y, width, height; zero size = the whole default target
    /// A tile of the viewport (sort-first rendering, multi_device.hpp): x, y, width, height in
    /// pixels; zero size: none. Only these pixels are drawn, and the instances are culled against
    /// its columns (its rows: all of them), so what it draws is the whole frame's there, to the
    /// bit. A pass with a scissor draws in one phase (no occlusion culling).
    glm::ivec4 scissor{0};
    std::uint8_t contexts = material_context::bit(material_context::world);  ///< material passes it draws

    std::uint32_t prepare(frame_context& ctx) override;
    void encode(frame_context& ctx) override;
    queue_stats stats() const override { return queue_.stats(); }

    /// Its queue: what it culled, sorted and drew.
    const render_queue& queue() const { return queue_; }

private:
    render_queue queue_;
};

}  // namespace pace
