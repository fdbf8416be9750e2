/// \file
/// Bounding spheres: the culling volume of meshes, submeshes and instances.
#pragma once

#include <span>

#include "pace/base/math.hpp"

namespace pace {

/// A sphere around a mesh or an instance, for culling.
struct bounding_sphere {
    glm::vec3 center{0.0f};  ///< its centre
    float radius = 0.0f;  ///< its radius (0: a point)
};

/// Ritter's approximate minimal sphere: within a few percent of optimal, one pass plus a grow pass.
bounding_sphere compute_bounding_sphere(std::span<const glm::vec3> points);

/// The sphere that encloses `local` after `transform` (radius scaled by the largest axis scale).
bounding_sphere transform_sphere(const bounding_sphere& local, const glm::mat4& transform);

}  // namespace pace
