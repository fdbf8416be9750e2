/// \file
/// The cull stage's level choice for an instance set, eight instances a step on SSE2: each
/// visible instance's level from its projected size and the level it drew before (as
/// lod_thresholds::select picks it), and its (level, variant) pair as one number, which the
/// stage counts per culling chunk and the key stage looks its queue group up by.
///
/// The thresholds decrease with the level (lod_thresholds::make), so the instances of a size
/// below threshold k are below every finer one's too, and select's walk down from the previous
/// level and up again is a count of comparisons: with d the thresholds the size is below when
/// moving to a finer level (t·(1 + h)), u those when moving to a coarser one (t·(1 − h)),
/// the level is max(min(previous, d), u), and for an instance not drawn before the count of the
/// plain thresholds. The products are the same floats select forms, so both give the same level.
#pragma once

#include <cstddef>
#include <cstdint>

#include "pace/frame/lod.hpp"

namespace pace {

inline constexpr std::uint16_t no_combination = 0xffff;  ///< an instance the mask leaves out

/// For instances [0, count) with mask[k] set: levels[k] becomes the level of projected size
/// pixels[k] for one that drew levels[k] before (no_level: none; every level 0 without `lod`),
/// and combination[k] = level * variants + min(variant[k], variants - 1). Where the mask is
/// clear, levels[k] stays and combination[k] is no_combination. Needs levels * variants below
/// no_combination.
void pick_levels(const lod_thresholds& th, bool lod, std::uint32_t variants, const float* pixels, const std::uint8_t* mask,
                 const std::uint8_t* variant, std::size_t count, std::uint8_t* levels, std::uint16_t* combination);
/// The same, one instance at a time with lod_thresholds::select: the reference the vector path is
/// tested against.
void pick_levels_scalar(const lod_thresholds& th, bool lod, std::uint32_t variants, const float* pixels,
                        const std::uint8_t* mask, const std::uint8_t* variant, std::size_t count, std::uint8_t* levels,
                        std::uint16_t* combination);

/// Adds to counts[c] the instances [0, count) whose combination is c (those of no_combination
/// left out), for c below `combinations`.
void count_combinations(const std::uint16_t* combination, std::size_t count, std::uint32_t combinations,
                        std::uint32_t* counts);

}  // namespace pace
