/// \file
/// The sky box pass: a cube around the viewer drawn with the view's orientation only (thesis
/// 3.3.6's first layer), so it stays at the horizon wherever the camera goes. Its colour comes
/// from the direction: horizon to zenith above, the ground colour below. It draws no depth
/// (it sits at the far plane), so the world drawn after it covers it.
#pragma once

#include <memory>

#include "pace/device/backend.hpp"
#include "pace/frame/camera.hpp"
#include "pace/passes/pass_drawable.hpp"
#include "pace/frame/render_pass.hpp"

namespace pace {

/// A pass that draws a sky gradient over the whole target.
class sky_box_pass final : public render_pass {
public:
    /// The sky's zenith, horizon and ground colours.
    struct colors {
        glm::vec4 zenith{0.22f, 0.40f, 0.80f, 1.0f};  ///< overhead
        glm::vec4 horizon{0.75f, 0.85f, 0.95f, 1.0f};  ///< at the horizon
        glm::vec4 ground{0.30f, 0.28f, 0.25f, 1.0f};  ///< below the horizon
    };

    /// Creates the cube, the sky program's pipeline and its colours on `b`, which must outlive the
    /// pass; `follows` is the camera whose orientation it takes each frame (usually the world's).
    static result<std::unique_ptr<sky_box_pass>> create(backend& b, const camera& follows, const colors& c,
                                                        std::string name = "sky");
    /// The sky with the default colours.
    static result<std::unique_ptr<sky_box_pass>> create(backend& b, const camera& follows) {
        return create(b, follows, colors{});
    }

    render_target_handle target;  ///< {} = the default target
    /// The sky covers every pixel, so it needs no colour clear; the depth clear readies the
    /// target for the world (whose own pass then clears nothing, or depth only).
    std::uint32_t clear_flags = clear_depth_bit;
    float clear_depth = 1.0f;  ///< the depth it clears to

    std::uint32_t prepare(frame_context& ctx) override;
    void encode(frame_context& ctx) override;

private:
    sky_box_pass(std::string name, const camera& follows, pass_drawable cube)
        : render_pass(std::move(name)), follows_(follows), cube_(std::move(cube)) {}

    const camera& follows_;
    pass_drawable cube_;
};

}  // namespace pace
