// Render targets: off-screen colour and depth a pass draws into and a later pass samples.
#pragma once

#include <cstdint>
#include <string>

#include "pace/texture.hpp"

namespace pace {

struct render_target_desc {
    std::string name;
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    texture_format color_format = texture_format::rgba8;
    bool has_depth = true;
};

}  // namespace pace
