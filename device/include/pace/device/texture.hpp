/// \file
/// Texture and sampler descriptors.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace pace {

/// rgba8 and srgb8_alpha8 texels are 4 bytes (r first); rgba16f is 4 halves, rgba32f 4 floats,
/// r32f one float, r32ui one 32-bit unsigned integer (a usampler2D reads it, with nearest
/// filtering only), depth32f one float. Float and integer formats hold data the shaders read (an
/// animation's bone palette, say): sampled, not drawn into. depth24_stencil8 is a render target's
/// depth (render_target_desc::depth_format), sampled as its depth.
enum class texture_format : std::uint8_t { rgba8, srgb8_alpha8, depth32f, rgba16f, rgba32f, r32f, r32ui, depth24_stencil8 };

/// Bytes of one texel of `format`.
std::uint32_t bytes_per_texel(texture_format format);
/// Whether a render target may draw colour into it.
inline bool is_color_target_format(texture_format f) { return f == texture_format::rgba8 || f == texture_format::srgb8_alpha8; }
/// Whether `f` holds depth.
inline bool is_depth_format(texture_format f) { return f == texture_format::depth32f || f == texture_format::depth24_stencil8; }
/// How a texture is filtered: nearest, linear, or linear between mipmaps.
enum class texture_filter : std::uint8_t { nearest, linear, linear_mipmap };

/// The format's name, as messages print it.
std::string_view to_string(texture_format format);

/// A texture to create: its size, format, mipmaps and optional texels.
struct texture_desc {
    std::string name{};  ///< debug label
    std::uint32_t width = 0;  ///< texels
    std::uint32_t height = 0;  ///< texels
    texture_format format = texture_format::rgba8;  ///< its texel format
    bool generate_mipmaps = false;  ///< whether the backend generates its mipmaps from level 0
    std::span<const std::byte> pixels{};  ///< width*height texels, row 0 first; may be empty
};

/// How a texture is sampled: filter and wrap.
struct sampler_desc {
    texture_filter filter = texture_filter::linear;  ///< how texels are filtered
    bool repeat = true;  ///< coordinates outside 0..1 wrap (else they clamp to the edge)
};

}  // namespace pace
