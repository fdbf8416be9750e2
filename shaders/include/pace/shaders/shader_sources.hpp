/// \file
/// The GLSL sources of shaders/, embedded at build time (includes already spliced in), so a
/// binary needs no shader files at run time. Backends look programs up by name.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace pace {

/// A built-in GLSL source, embedded at build time, by name.
struct shader_source {
    std::string_view name{};  ///< file name in shaders/, e.g. "flat_color.vert"
    std::string_view text{};  ///< the file's text, pace.glsl and the shared layouts spliced in
};

/// Every built-in source, in the build's order.
std::span<const shader_source> shader_sources();
/// nullptr when there is no such file.
const shader_source* find_shader(std::string_view name);

}  // namespace pace
