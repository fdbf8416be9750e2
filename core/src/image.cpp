#include "pace/image.hpp"

#include <cstring>

#include <stb_image.h>
#include <stb_image_write.h>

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
    if (!stbi_write_png(path.string().c_str(), int(image.width), int(image.height), 4, last_row, -stride))
        return make_error(log_code::io_error, "cannot write " + path.string());
    return {};
}

result<image_rgba8> read_png(const std::filesystem::path& path) {
    int w = 0, h = 0, n = 0;
    stbi_uc* data = stbi_load(path.string().c_str(), &w, &h, &n, 4);
    if (!data) {
        const char* why = stbi_failure_reason();
        return make_error(std::filesystem::exists(path) ? log_code::parse_error : log_code::file_not_found,
                          "cannot read " + path.string() + ": " + (why ? why : "unknown error"));
    }
    image_rgba8 img{std::uint32_t(w), std::uint32_t(h), std::vector<std::uint8_t>(std::size_t(w) * h * 4)};
    const std::size_t stride = std::size_t(w) * 4;
    for (int y = 0; y < h; ++y) std::memcpy(img.pixels.data() + y * stride, data + std::size_t(h - 1 - y) * stride, stride);
    stbi_image_free(data);
    return img;
}

}  // namespace pace
