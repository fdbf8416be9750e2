// The one math vocabulary of Pace: GLM, configured once for every target.
// Depth runs 0..1 (Vulkan convention) on every backend, so one projection matrix serves all;
// GLM_FORCE_DEPTH_ZERO_TO_ONE is set on the pace_core target so no translation unit disagrees.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_precision.hpp>
#include <glm/gtc/type_ptr.hpp>

#ifndef GLM_FORCE_DEPTH_ZERO_TO_ONE
#error "pace: build with GLM_FORCE_DEPTH_ZERO_TO_ONE (link the pace_core target)"
#endif
