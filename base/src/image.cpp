#include "pace/base/image.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <optional>
#include <limits>
#include <string>

#include <stb_image.h>
#include <stb_image_write.h>

#include "pace/base/file_io.hpp"

namespace pace {

rgba8 image_rgba8::at(std::uint32_t x, std::uint32_t y) const {
    const std::uint8_t* p = pixels.data() + (std::size_t(y) * width + x) * 4;
    return {p[0], p[1], p[2], p[3]};
}

status write_png(const image_rgba8& image, const std::filesystem::path& path) {
    if (image.width == 0 || image.height == 0 || image.pixels.size() != std::size_t(image.width) * image.height * 4)
        return make_error(log_code::invalid_argument, "write_png " + path.string() + ": image has no pixels");
    // The one flip: memory row 0 is the bottom of the picture, PNG row 0 is the top. A negative
    // stride makes stb write the rows bottom-up without a copy.
    const int stride = int(image.width) * 4;
    const std::uint8_t* last_row = image.pixels.data() + std::size_t(image.height - 1) * stride;
    // Encoded in memory and written here, so a full disk or a closed pipe is an error: stb's own
    // file writer does not check its writes.
    std::string png;
    auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data), std::size_t(size));
    };
    if (!stbi_write_png_to_func(append, &png, int(image.width), int(image.height), 4, last_row, -stride))
        return make_error(log_code::io_error, "cannot encode " + path.string());
    std::FILE* f = std::fopen(path.string().c_str(), "wb");
    if (!f) return make_error(log_code::io_error, "cannot write " + path.string() + ": " + std::strerror(errno));
    const bool written = std::fwrite(png.data(), 1, png.size(), f) == png.size();
    const bool closed = std::fclose(f) == 0;
    if (!written || !closed) return make_error(log_code::io_error, "cannot write " + path.string() + ": " + std::strerror(errno));
    return {};
}

namespace {

constexpr unsigned char png_signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

// A PNG's IHDR size, read directly: stb_image's header check refuses large images with
// "unknown image type" after trying every other format, so the size it refused is said here.
std::optional<std::pair<std::uint64_t, std::uint64_t>> png_size(std::span<const std::byte> bytes) {
    if (bytes.size() < 24 || std::memcmp(bytes.data(), png_signature, 8) != 0 || std::memcmp(bytes.data() + 12, "IHDR", 4) != 0)
        return std::nullopt;
    auto be32 = [&](std::size_t at) {
        std::uint64_t v = 0;
        for (std::size_t i = 0; i < 4; ++i) v = v << 8 | std::uint64_t(bytes[at + i]);
        return v;
    };
    return std::pair{be32(16), be32(20)};
}

}  // namespace

result<image_size> image_header(std::span<const std::byte> bytes, std::string_view name, const image_read_options& options) {
    const std::string file(name);
    if (!options.any_format && (bytes.size() < 8 || std::memcmp(bytes.data(), png_signature, 8) != 0))
        return make_error(log_code::parse_error, "cannot read " + file + ": not a PNG file");
    if (bytes.size() > std::size_t(std::numeric_limits<int>::max()))
        return make_error(log_code::input_too_large, "cannot read " + file + ": the file is too large");
    const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
    int w = 0, h = 0, n = 0;
    std::uint64_t width = 0, height = 0;
    if (stbi_info_from_memory(data, int(bytes.size()), &w, &h, &n)) {
        width = std::uint64_t(std::max(w, 0)), height = std::uint64_t(std::max(h, 0));
    } else if (auto png = png_size(bytes); png && (png->first > options.max_side || png->second > options.max_side)) {
        width = png->first, height = png->second;
    } else {
        const char* why = stbi_failure_reason();
        return make_error(log_code::parse_error, "cannot read " + file + ": " + (why ? why : "not an image"));
    }
    // The header's claim is checked before anything is allocated for it.
    if (width == 0 || height == 0 || width > options.max_side || height > options.max_side || width * height > options.max_pixels)
        return make_error(log_code::input_too_large, "cannot read " + file + ": " + std::to_string(width) + "x" + std::to_string(height) +
                                                         " is over the limit of " + std::to_string(options.max_side) +
                                                         " pixels a side and " + std::to_string(options.max_pixels) + " pixels");
    return image_size{std::uint32_t(width), std::uint32_t(height)};
}

result<image_rgba8> decode_image(std::span<const std::byte> bytes, std::string_view name, const image_read_options& options) {
    const std::string file(name);
    auto header = image_header(bytes, name, options);
    if (!header) return header.err();
    const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
    int w = 0, h = 0, n = 0;
    stbi_uc* pixels = stbi_load_from_memory(data, int(bytes.size()), &w, &h, &n, 4);
    if (!pixels) {
        const char* why = stbi_failure_reason();
        return make_error(log_code::parse_error, "cannot read " + file + ": " + (why ? why : "unknown error"));
    }
    image_rgba8 img{std::uint32_t(w), std::uint32_t(h), std::vector<std::uint8_t>(std::size_t(w) * h * 4)};
    const std::size_t stride = std::size_t(w) * 4;
    for (int y = 0; y < h; ++y) std::memcpy(img.pixels.data() + y * stride, pixels + std::size_t(h - 1 - y) * stride, stride);
    stbi_image_free(pixels);
    return img;
}

result<image_rgba8> read_png(const std::filesystem::path& path, const image_read_options& options) {
    auto bytes = read_file(path, max_image_file_bytes, "image");
    if (!bytes) {
        error e = bytes.err();
        e.message = "cannot read " + e.message;
        return e;
    }
    return decode_image(std::as_bytes(std::span(bytes->data(), bytes->size())), path.string(), options);
}

}  // namespace pace
