// The image reader (pace-compare's and the textures' input) in every format stb_image knows,
// with the size limits checked from the header before decoding.
#include <cstddef>
#include <cstdint>
#include <span>

#include "pace/base/image.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const pace::image_read_options small{.any_format = true, .max_side = 4096, .max_pixels = 1u << 20};
    auto img = pace::decode_image(std::as_bytes(std::span(data, size)), "fuzz.img", small);
    if (img && img->pixels.size() != std::size_t(img->width) * img->height * 4) __builtin_trap();
    return 0;
}
