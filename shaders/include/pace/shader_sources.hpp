// The GLSL sources of shaders/, embedded at build time (includes already spliced in), so a
// binary needs no shader files at run time. Backends look programs up by name.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace pace {

struct shader_source {
    std::string_view name;  // file name in shaders/, e.g. "flat_color.vert"
    std::string_view text;
};

std::span<const shader_source> shader_sources();
// nullptr when there is no such file.
const shader_source* find_shader(std::string_view name);

// The same sources compiled to SPIR-V for Vulkan 1.3 (glslang, VULKAN defined).
struct spirv_module {
    std::string_view name;  // e.g. "flat_color.vert"
    std::span<const std::uint32_t> words;
};
std::span<const spirv_module> spirv_modules();
const spirv_module* find_spirv(std::string_view name);
// The locations (below 64, as bits) of the module's input variables: what a vertex shader reads.
std::uint64_t spirv_input_locations(const spirv_module& module);

}  // namespace pace
