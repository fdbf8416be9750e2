// Texture and sampler descriptors.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace pace {

enum class texture_format : std::uint8_t { rgba8, srgb8_alpha8, depth32f };
enum class texture_filter : std::uint8_t { nearest, linear, linear_mipmap };

std::string_view to_string(texture_format format);

struct texture_desc {
    std::string name;
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    texture_format format = texture_format::rgba8;
    bool generate_mipmaps = false;
    std::span<const std::byte> pixels{};  // width*height texels, row 0 first; may be empty
};

struct sampler_desc {
    texture_filter filter = texture_filter::linear;
    bool repeat = true;
};

}  // namespace pace
