/// \file
/// RGBA8 images in memory order: row 0 is the first row a backend's read-back returns, which
/// under Pace's conventions is the bottom of the picture (clip-space y = -1). PNG files are
/// written upright: write_png flips rows once, read_png flips them back. Nowhere else flips.
#pragma once

#include <cstdint>
#include <cstddef>
#include <filesystem>
#include <span>
#include <string_view>
#include <vector>

#include "pace/base/result.hpp"

namespace pace {

/// One RGBA8 pixel.
struct rgba8 {
    /// channels, 0 to 255 @{
    std::uint8_t r = 0, g = 0, b = 0, a = 0;
    /// @}
    /// Same channels.
    friend bool operator==(rgba8, rgba8) = default;
};

/// An RGBA8 image in memory order, row 0 first.
struct image_rgba8 {
    std::uint32_t width = 0;  ///< pixels
    std::uint32_t height = 0;  ///< pixels
    std::vector<std::uint8_t> pixels{};  ///< width * height * 4, row 0 first

    /// The pixel at (x, y), row 0 first.
    rgba8 at(std::uint32_t x, std::uint32_t y) const;
};

/// What an image input may be: PNG only unless any_format (then what stb_image reads: TGA, BMP,
/// JPEG, ...), and no larger than the limits, checked from the header before decoding.
struct image_read_options {
    bool any_format = false;  ///< accept any format stb_image reads, not only PNG
    std::uint32_t max_side = 16384;  ///< the largest side accepted, pixels
    std::uint64_t max_pixels = 1ull << 26;  ///< 64 Mpixels: 256 MiB of RGBA8
};

/// An image's size as its header declares it.
struct image_size {
    std::uint32_t width = 0;  ///< pixels
    std::uint32_t height = 0;  ///< pixels
};

/// The size an encoded image declares, checked against `options` without decoding it; errors as
/// decode_image's.
result<image_size> image_header(std::span<const std::byte> bytes, std::string_view name, const image_read_options& options = {});

/// Fails on a full disk or a closed file as well as on an unopenable path.
status write_png(const image_rgba8& image, const std::filesystem::path& path);
/// A file of at most max_image_file_bytes (file_io.hpp), decoded within `options`.
result<image_rgba8> read_png(const std::filesystem::path& path, const image_read_options& options = {});
/// The same from the file's bytes; `name` stands for the file in errors.
result<image_rgba8> decode_image(std::span<const std::byte> bytes, std::string_view name,
                                 const image_read_options& options = {});

}  // namespace pace
