// Render targets: off-screen colour and depth a pass draws into and a later pass samples
// (backend::target_texture, backend::target_depth_texture).
#pragma once

#include <cstdint>
#include <string>

#include "pace/result.hpp"
#include "pace/texture.hpp"

namespace pace {

struct render_target_desc {
    std::string name;
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    texture_format color_format = texture_format::rgba8;
    bool has_color = true;  // false: a depth-only target (a shadow map); needs has_depth
    bool has_depth = true;
};

// What every backend refuses in a render target description.
inline status check_attachments(const render_target_desc& d) {
    if (d.width == 0 || d.height == 0) return make_error(log_code::invalid_argument, "render target '" + d.name + "': size is 0");
    if (d.has_color && d.color_format == texture_format::depth32f)
        return make_error(log_code::invalid_argument, "render target '" + d.name + "': colour format cannot be depth32f");
    if (!d.has_color && !d.has_depth)
        return make_error(log_code::invalid_argument, "render target '" + d.name + "': neither colour nor depth");
    return {};
}

}  // namespace pace
