// RGBA8 images in memory order: row 0 is the first row a backend's read-back returns, which
// under Pace's conventions is the bottom of the picture (clip-space y = -1). PNG files are
// written upright: write_png flips rows once, read_png flips them back. Nowhere else flips.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "pace/result.hpp"

namespace pace {

struct rgba8 {
    std::uint8_t r = 0, g = 0, b = 0, a = 0;
    friend bool operator==(rgba8, rgba8) = default;
};

struct image_rgba8 {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<std::uint8_t> pixels;  // width * height * 4, row 0 first

    rgba8 at(std::uint32_t x, std::uint32_t y) const;
};

status write_png(const image_rgba8& image, const std::filesystem::path& path);
result<image_rgba8> read_png(const std::filesystem::path& path);

}  // namespace pace
