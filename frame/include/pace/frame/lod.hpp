/// \file
/// Levels of detail: which level of a crowd model an instance draws, from its projected size.
/// 
/// Level 0 is the finest. Level k is drawn while the instance's projected diameter in pixels is
/// at least min_pixels[k] (and below min_pixels[k - 1]); the last level's threshold is 0. Around
/// each threshold t lies a hysteresis band: an instance drawn at the finer level last frame moves
/// to the coarser only below t·(1 − h), and back only above t·(1 + h), so one standing at a
/// threshold keeps its level. The choice depends on the size and the previous level only, so it
/// is the same for any thread count.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "pace/base/result.hpp"

namespace pace {

inline constexpr std::uint32_t max_lod_levels = 8;  ///< Levels of detail a model may have.
inline constexpr std::uint8_t no_level = 0xff;  ///< an instance not drawn before: no band applies

/// The projected sizes at which levels change, with their hysteresis band.
struct lod_thresholds {
    /// per level, finest first: drawn while the projected size is at least this
    std::array<float, max_lod_levels> min_pixels{};
    std::uint32_t count = 1;  ///< levels
    float hysteresis = 0.1f;  ///< the band around each threshold, a fraction of it

    /// Thresholds finest first, strictly decreasing, the last 0; hysteresis in [0, 0.5).
    static result<lod_thresholds> make(std::span<const float> min_pixels, float hysteresis);
    /// The level of an instance of projected size `pixels` that drew `previous` last (no_level:
    /// none), keeping to it inside the band.
    std::uint8_t select(float pixels, std::uint8_t previous) const {
        if (previous >= count) {  // no band: the plain level of this size
            std::uint8_t level = 0;
            while (level + 1u < count && pixels < min_pixels[level]) ++level;
            return level;
        }
        std::uint8_t level = previous;
        while (level > 0 && pixels >= min_pixels[level - 1] * (1.0f + hysteresis)) --level;
        while (level + 1u < count && pixels < min_pixels[level] * (1.0f - hysteresis)) ++level;
        return level;
    }
};

}  // namespace pace
