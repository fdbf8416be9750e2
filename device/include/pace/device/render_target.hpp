/// \file
/// Render targets: off-screen colour and depth a pass draws into and a later pass samples
/// (backend::target_texture, backend::target_depth_texture).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "pace/base/result.hpp"
#include "pace/device/texture.hpp"

namespace pace {

/// A width and a height in pixels.
struct extent2d {
    std::uint32_t width = 0;  ///< pixels
    std::uint32_t height = 0;  ///< pixels
    /// Same size.
    friend bool operator==(const extent2d&, const extent2d&) = default;
};

/// One side of a target that is `scale` times the default target's: at least one pixel.
inline std::uint32_t scaled_side(std::uint32_t side, float scale) {
    return std::max(1u, std::uint32_t(float(side) * scale));
}

/// A render target to create: colour and depth formats, a size or a scale of the default target.
struct render_target_desc {
    std::string name{};  ///< debug label
    std::uint32_t width = 0;  ///< pixels; 0 with height 0: `scale` of the default target
    std::uint32_t height = 0;  ///< pixels
    /// Above 0: the target is this fraction of the default target (width and height stay 0), and
    /// follows it when the backend is resized, keeping its handle and its textures' handles. A
    /// half-resolution effect buffer is 0.5; a target of the frame's own size is 1.
    float scale = 0.0f;
    texture_format color_format = texture_format::rgba8;  ///< its colour texture's format
    bool has_color = true;  ///< false: a depth-only target (a shadow map); needs has_depth
    bool has_depth = true;  ///< whether it has a depth texture
    texture_format depth_format = texture_format::depth32f;  ///< or depth24_stencil8
    /// 1, 2 or 4. A multisampled target draws into samples per pixel and resolves its colour into
    /// its colour texture as each pass ends (the average of the samples); its depth is the
    /// pass's own, not sampled afterwards.
    std::uint32_t samples = 1;
};

inline constexpr float max_target_scale = 16.0f;  ///< The largest scale of the default target a target may ask for.

/// The size a target of this description has beside a default target of `frame` pixels.
inline extent2d target_extent(const render_target_desc& d, extent2d frame) {
    if (d.scale > 0.0f) return {scaled_side(frame.width, d.scale), scaled_side(frame.height, d.scale)};
    return {d.width, d.height};
}

/// What every backend refuses in a render target description.
inline status check_attachments(const render_target_desc& d) {
    if (!(d.scale >= 0.0f && d.scale <= max_target_scale))  // NaN fails too
        return make_error(log_code::invalid_argument, "render target '" + d.name + "': scale " + std::to_string(d.scale) +
                                                          " is not between 0 and " + std::to_string(int(max_target_scale)));
    if (d.scale > 0.0f && (d.width != 0 || d.height != 0))
        return make_error(log_code::invalid_argument,
                          "render target '" + d.name + "': give a size or a scale of the default target, not both");
    if (d.scale == 0.0f && (d.width == 0 || d.height == 0))
        return make_error(log_code::invalid_argument, "render target '" + d.name + "': size is 0");
    if (d.has_color && !is_color_target_format(d.color_format))
        return make_error(log_code::invalid_argument, "render target '" + d.name + "': colour format cannot be " +
                                                          std::string(to_string(d.color_format)) + " (rgba8 or srgb8_alpha8)");
    if (!d.has_color && !d.has_depth)
        return make_error(log_code::invalid_argument, "render target '" + d.name + "': neither colour nor depth");
    if (d.has_depth && !is_depth_format(d.depth_format))
        return make_error(log_code::invalid_argument, "render target '" + d.name + "': depth format cannot be " +
                                                          std::string(to_string(d.depth_format)) +
                                                          " (depth32f or depth24_stencil8)");
    if (d.samples != 1 && d.samples != 2 && d.samples != 4)
        return make_error(log_code::invalid_argument, "render target '" + d.name + "': " + std::to_string(d.samples) +
                                                          " samples (1, 2 or 4)");
    if (d.samples > 1 && !d.has_color)
        return make_error(log_code::invalid_argument,
                          "render target '" + d.name + "': a multisampled target has colour to resolve");
    return {};
}

}  // namespace pace
