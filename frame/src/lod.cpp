#include "pace/frame/lod.hpp"

#include <string>

namespace pace {

result<lod_thresholds> lod_thresholds::make(std::span<const float> min_pixels, float hysteresis) {
    if (min_pixels.empty() || min_pixels.size() > max_lod_levels)
        return make_error(log_code::invalid_argument, "LOD: " + std::to_string(min_pixels.size()) +
                                                          " levels (need 1 to " + std::to_string(max_lod_levels) + ")");
    for (std::size_t k = 1; k < min_pixels.size(); ++k)
        if (!(min_pixels[k] < min_pixels[k - 1]))
            return make_error(log_code::invalid_argument,
                              "LOD thresholds out of order: level " + std::to_string(k) + " starts at " +
                                  std::to_string(min_pixels[k]) + " px, not below level " + std::to_string(k - 1) +
                                  "'s " + std::to_string(min_pixels[k - 1]) + " px (finest first, decreasing)");
    if (min_pixels.back() != 0.0f)
        return make_error(log_code::invalid_argument, "LOD thresholds: the last level must start at 0 px (it has " +
                                                          std::to_string(min_pixels.back()) + ")");
    if (!(hysteresis >= 0.0f && hysteresis < 0.5f))
        return make_error(log_code::invalid_argument,
                          "LOD hysteresis " + std::to_string(hysteresis) + " is outside [0, 0.5)");
    lod_thresholds out;
    out.count = static_cast<std::uint32_t>(min_pixels.size());
    for (std::size_t k = 0; k < min_pixels.size(); ++k) out.min_pixels[k] = min_pixels[k];
    out.hysteresis = hysteresis;
    return out;
}

}  // namespace pace
