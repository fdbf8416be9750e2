/// \file
/// The per-instance arithmetic of an instance set's cull stage, four instances a step on SSE2:
/// each instance's sphere (the model's, scaled, rotated and moved with it) tested against the
/// frustum, and its distance (over the far plane) and projected size; eight instances a step
/// where the processor has AVX2. The vector path computes every
/// value as the scalar one does, operation for operation (no fused multiply-adds), so both give
/// the same bits and the frame the same hash on any machine.
#pragma once

#include <cstddef>
#include <cstdint>

#include "pace/base/math.hpp"
#include "pace/frame/cull_grid.hpp"

namespace pace {

/// What the cull stage tests every instance of a set against.
struct instance_cull_view {
    frustum_planes planes{};
    glm::vec3 eye{0.0f};  ///< the camera's position
    float inv_far = 1.0f;  ///< 1 / the far plane's distance
    glm::vec3 centre{0.0f};  ///< the model's bounding sphere, in its own space
    float radius = 0.0f;
    float lod_scale = 0.0f;  ///< projected diameter in pixels = radius * lod_scale (/ distance, perspective)
    bool perspective = true;
};

/// For instances [0, count) of the arrays: mask[k] = 1 where the sphere meets the frustum (else
/// 0), and for those depth01[k] (the distance over the far plane: what sort_key::quantize_depth
/// takes, for the instances whose level is sorted by depth) and pixels[k] (the projected
/// diameter); both are written for every instance, meaningful where the mask is set.
void cull_instances(const instance_cull_view& view, const glm::vec3* positions, const glm::quat* rotations,
                    const float* scales, std::size_t count, std::uint8_t* mask, float* depth01, float* pixels);
/// The same four instances a step on SSE2 only (cull_instances takes eight a step where the
/// processor has AVX2, then this): the path a processor without AVX2 takes, tested here too.
void cull_instances_sse2(const instance_cull_view& view, const glm::vec3* positions, const glm::quat* rotations,
                         const float* scales, std::size_t count, std::uint8_t* mask, float* depth01, float* pixels);
/// The same, one instance at a time: the reference the vector path is tested against.
void cull_instances_scalar(const instance_cull_view& view, const glm::vec3* positions, const glm::quat* rotations,
                           const float* scales, std::size_t count, std::uint8_t* mask, float* depth01, float* pixels);

}  // namespace pace
