/// \file
/// The one math vocabulary of Pace: GLM, configured once for every target.
/// Depth runs 0..1 (Vulkan convention) on every backend, so one projection matrix serves all.
/// Pace calls GLM's explicit *_ZO projections (camera.cpp), so it needs no GLM configuration macro
/// and imposes none on the application: a projection the application builds itself for Pace must
/// map depth to 0..1 too (glm::perspectiveRH_ZO, or camera::set_perspective).
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_precision.hpp>
#include <glm/gtc/type_ptr.hpp>
