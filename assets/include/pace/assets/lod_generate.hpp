/// \file
/// LOD generation at load time, with meshoptimizer: each coarser level is the mesh's index
/// buffer simplified (meshopt_simplify, submesh by submesh, so materials keep their triangles),
/// and every level's indices are reordered for the post-transform vertex cache
/// (meshopt_optimizeVertexCache). Levels share the mesh's vertices.
#pragma once

#include <span>
#include <vector>

#include "pace/frame/mesh.hpp"
#include "pace/base/result.hpp"

namespace pace {

/// The triangle ratios of the coarser levels to generate, finest first.
struct lod_generate_options {
    /// Per coarser level, the fraction of the mesh's triangles to aim for (decreasing, in (0, 1)).
    std::vector<float> ratios{0.25f, 0.06f};
    /// The largest geometric error allowed, relative to the mesh's extent.
    float max_error = 0.05f;
};

/// One generated level: its mesh data and the error meshoptimizer measured.
struct lod_mesh {
    mesh_data mesh{};  ///< the level's vertices and indices
    /// The largest geometric deviation from the mesh, relative to its extent (meshopt's error,
    /// the largest over the submeshes): drawn at d pixels across, the level is off by about
    /// error * d pixels, so it may stand in for level 0 below 0.5 / error pixels.
    float error = 0.0f;
};

/// Level 0 (the mesh, its indices optimised) first, then one mesh per ratio. A submesh that
/// cannot be simplified as far keeps what meshopt_simplify reached, then the sloppy simplifier's.
result<std::vector<lod_mesh>> generate_lods(const mesh_data& mesh, const lod_generate_options& options = {});

}  // namespace pace
