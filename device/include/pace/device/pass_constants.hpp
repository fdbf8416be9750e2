/// \file
/// The per-pass uniform block every program sees at binding 0: the camera of the pass and the
/// viewport. std140 layout, shared by GLSL (shaders/pace.glsl) and C++.
#pragma once

#include "pace/base/math.hpp"

namespace pace {

/// The block every program reads per pass: camera, light, clock and target size.
struct pass_constants {
    glm::mat4 view{1.0f};  ///< world to view
    glm::mat4 projection{1.0f};  ///< view to clip
    glm::mat4 view_projection{1.0f};  ///< projection * view
    glm::vec4 camera_position{0.0f};  ///< w unused
    glm::vec4 viewport{0.0f};         ///< x, y, width, height in pixels
    glm::vec4 time{0.0f};             ///< x: the renderer's time in seconds (renderer::set_time), the clock animations play by
};
static_assert(sizeof(pass_constants) == 240, "std140 layout of pass_block in shaders/pace.glsl");

}  // namespace pace
