/// \file
/// Image comparison: how far apart two RGBA8 images are, and whether that is within a rule.
/// The conformance suite and the pace-compare tool share it, so a failure a test reports can be
/// reproduced on the command line with the same numbers.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "pace/base/image.hpp"
#include "pace/base/result.hpp"

namespace pace::compare {

/// When two images count as equal. A pixel differs when any channel differs by more than
/// `channel`. With `shift` = 1 a differing pixel is excused when the other image holds its value
/// (within `channel`) at one of the eight neighbours, in both directions: that is how a fill-rule
/// tie on a shared edge shows. Excused pixels are bounded by `max_shifted_fraction`, so a whole
/// picture moved by a pixel is still rejected.
struct tolerance {
    int channel = 0;  ///< a channel may differ by this much and the pixel count as equal
    double max_fraction = 0.0;  ///< of all pixels, differing and not excused
    int shift = 0;              ///< 0 or 1
    double max_shifted_fraction = 0.0001;  ///< of all pixels, excused by a one-pixel shift

    /// Pixel for pixel.
    static tolerance exact() { return {}; }
    /// Within 2 per channel on 0.1% of the pixels: shading that rounds differently.
    static tolerance shaded() { return {.channel = 2, .max_fraction = 0.001}; }
};

/// A rectangle of pixels, for the bounding box of the differences.
struct pixel_box {
    /// inclusive, memory order @{
    std::uint32_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    /// @}
    bool empty = true;  ///< no pixel differs
};

/// Pixels by the largest difference over their four channels, in buckets that double:
/// 0, 1, 2, 3-4, 5-8, 9-16, 17-32, 33-64, 65-128, 129-255.
inline constexpr std::array<int, 10> histogram_upper = {0, 1, 2, 4, 8, 16, 32, 64, 128, 255};

/// How two images differ: pixels over the tolerance, the largest channel difference, where.
struct diff_stats {
    /// of both images, pixels @{
    std::uint32_t width = 0, height = 0;
    /// @}
    std::array<int, 4> max_difference{};  ///< per channel, r g b a
    double mean_difference = 0.0;         ///< mean absolute difference over every channel of every pixel
    std::uint64_t differing = 0;          ///< pixels over the channel tolerance, excused or not
    std::uint64_t excused = 0;            ///< of those, matched within `shift` pixels
    double fraction = 0.0;                ///< (differing - excused) / pixels
    double shifted_fraction = 0.0;        ///< excused / pixels
    std::array<std::uint64_t, histogram_upper.size()> histogram{};  ///< pixels per bucket of histogram_upper
    pixel_box bounds{};                     ///< of the pixels over the tolerance
    double psnr = 0.0;                    ///< dB over r, g, b, a; infinity for identical images
    bool within = true;                   ///< the verdict under the tolerance used

    /// Pixels compared.
    std::uint64_t pixels() const { return std::uint64_t(width) * height; }
};

/// Fails (code invalid_argument) when the sizes differ: such images are not comparable.
result<diff_stats> diff(const image_rgba8& actual, const image_rgba8& expected, const tolerance& t);

/// |actual - expected| per channel times `gain` (saturating), opaque; same size as the inputs.
image_rgba8 difference_image(const image_rgba8& actual, const image_rgba8& expected, int gain = 16);
/// Red where pixels differ, yellow where a difference was excused by the shift, and the expected
/// image's luminance in dim green elsewhere, so the errors show in their context.
image_rgba8 error_mask(const image_rgba8& actual, const image_rgba8& expected, const tolerance& t);

/// One line: "equal" or "differs: 12 pixels (0.29%), max |d| r 255 g 0 b 0 a 0, ...".
std::string summary(const diff_stats& s);
/// The statistics and the tolerance as one JSON object (pace-compare --json).
std::string to_json(const diff_stats& s, const tolerance& t);

}  // namespace pace::compare
