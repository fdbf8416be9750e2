/// \file
/// What a frame tells of GPU culling (renderer::latest_gpu_counts, gpu_culling.cpp): the counters
/// of one pass and set, and what a GPU-culled source is. The culling itself is private to the
/// frame library (frame/src/gpu_culling.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <variant>

#include "pace/frame/lod.hpp"

namespace pace {

class instance_set;
class submission_list;

/// What GPU culling culls: an instance set's instances, or a submission list's transforms (its
/// records and spheres as the list holds them, each at level 0, in its transform's job group).
using cull_source = std::variant<const instance_set*, const submission_list*>;

/// A frame's counters for one pass and set.
struct gpu_cull_counts {
    bool valid = false;       ///< false until a frame with them is known done
    std::uint64_t frame = 0;  ///< the frame they are of
    std::array<std::uint32_t, max_lod_levels> lod_instances{};  ///< visible, per level
    std::uint32_t culled = 0;                                   ///< outside the frustum
    std::uint32_t occluded = 0;  ///< in the frustum, hidden by what the early draws drew, not drawn
    /// Instances drawn, over every level.
    std::uint32_t visible() const;
};

}  // namespace pace
