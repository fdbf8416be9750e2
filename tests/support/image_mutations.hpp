// Images with one known fault each, for the negative controls of the comparator and the
// conformance oracles: a shift, a changed pixel, swapped channels, a wrong size.
#pragma once

#include <cstring>
#include <utility>

#include "pace/base/image.hpp"

namespace pace::test {

// A picture with edges in both directions: four coloured rectangles on grey.
inline image_rgba8 picture(std::uint32_t w = 64, std::uint32_t h = 48) {
    image_rgba8 img{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 4)};
    for (std::uint32_t y = 0; y < h; ++y)
        for (std::uint32_t x = 0; x < w; ++x) {
            std::uint8_t* p = &img.pixels[(std::size_t(y) * w + x) * 4];
            const bool in_x = (x / 8) % 2, in_y = (y / 8) % 2;
            p[0] = in_x ? 220 : 40, p[1] = in_y ? 200 : 60, p[2] = std::uint8_t(x * 3), p[3] = 255;
        }
    return img;
}

inline image_rgba8 shifted_right(const image_rgba8& in) {
    image_rgba8 out = in;
    for (std::uint32_t y = 0; y < in.height; ++y)
        for (std::uint32_t x = in.width - 1; x > 0; --x)
            std::memcpy(&out.pixels[(std::size_t(y) * in.width + x) * 4], &in.pixels[(std::size_t(y) * in.width + x - 1) * 4], 4);
    return out;
}

inline image_rgba8 one_pixel_changed(const image_rgba8& in, std::uint32_t x, std::uint32_t y) {
    image_rgba8 out = in;
    std::uint8_t& r = out.pixels[(std::size_t(y) * in.width + x) * 4];
    r = std::uint8_t(r ^ 0x80);
    return out;
}

inline image_rgba8 channels_swapped(const image_rgba8& in) {
    image_rgba8 out = in;
    for (std::size_t i = 0; i < out.pixels.size(); i += 4) std::swap(out.pixels[i], out.pixels[i + 2]);
    return out;
}

inline image_rgba8 cropped(const image_rgba8& in) {
    image_rgba8 out{in.width - 1, in.height, {}};
    for (std::uint32_t y = 0; y < in.height; ++y)
        out.pixels.insert(out.pixels.end(), in.pixels.begin() + std::ptrdiff_t(std::size_t(y) * in.width * 4),
                          in.pixels.begin() + std::ptrdiff_t((std::size_t(y) * in.width + out.width) * 4));
    return out;
}

}  // namespace pace::test
