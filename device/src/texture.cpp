// Texture formats: their names and their sizes.
#include "pace/device/texture.hpp"

namespace pace {

std::string_view to_string(texture_format format) {
    switch (format) {
        case texture_format::rgba8: return "rgba8";
        case texture_format::srgb8_alpha8: return "srgb8_alpha8";
        case texture_format::depth32f: return "depth32f";
        case texture_format::rgba16f: return "rgba16f";
        case texture_format::rgba32f: return "rgba32f";
        case texture_format::r32f: return "r32f";
        case texture_format::r32ui: return "r32ui";
        case texture_format::depth24_stencil8: return "depth24_stencil8";
    }
    return "unknown";
}

std::uint32_t bytes_per_texel(texture_format format) {
    switch (format) {
        case texture_format::rgba8:
        case texture_format::srgb8_alpha8:
        case texture_format::depth32f:
        case texture_format::r32f:
        case texture_format::r32ui:
        case texture_format::depth24_stencil8: return 4;
        case texture_format::rgba16f: return 8;
        case texture_format::rgba32f: return 16;
    }
    return 4;
}

}  // namespace pace
