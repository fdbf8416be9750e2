// Names of the enumerations that appear in messages, dumps and reports.
#include "pace/barrier.hpp"
#include "pace/buffer.hpp"
#include "pace/commands.hpp"
#include "pace/material.hpp"
#include "pace/profiler.hpp"
#include "pace/texture.hpp"
#include "pace/vertex_format.hpp"

namespace pace {

namespace material_context {
std::optional<std::uint8_t> from_name(std::string_view n) {
    for (std::uint8_t c = 0; c < count; ++c)
        if (name(c) == n) return c;
    return std::nullopt;
}
std::string_view name(std::uint8_t context) {
    switch (context) {
        case world: return "world";
        case shadow: return "shadow";
        default: return "unknown";
    }
}
}  // namespace material_context


std::string access::to_string(std::uint32_t bits) {
    static constexpr const char* names[] = {"compute_read", "compute_write", "indirect", "vertex_input", "graphics_read",
                                            "transfer", "host_read"};
    std::string out;
    auto add = [&](std::string_view name) {
        if (!out.empty()) out.push_back('|');
        out.append(name);
    };
    for (std::uint32_t i = 0; i < std::size(names); ++i)
        if (bits & (1u << i)) add(names[i]);
    if (bits & ~all) add("unknown");
    return out.empty() ? "none" : out;
}

std::string_view to_string(buffer_usage usage) {
    switch (usage) {
        case buffer_usage::static_: return "static";
        case buffer_usage::dynamic: return "dynamic";
        case buffer_usage::static_write_only: return "static_write_only";
        case buffer_usage::dynamic_write_only: return "dynamic_write_only";
        case buffer_usage::dynamic_discardable: return "dynamic_discardable";
        case buffer_usage::mapped: return "mapped";
    }
    return "unknown";
}

std::string_view to_string(buffer_kind kind) {
    switch (kind) {
        case buffer_kind::vertex: return "vertex";
        case buffer_kind::index: return "index";
        case buffer_kind::instance: return "instance";
        case buffer_kind::uniform: return "uniform";
        case buffer_kind::storage: return "storage";
    }
    return "unknown";
}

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

std::string_view to_string(vertex_semantic semantic) {
    switch (semantic) {
        case vertex_semantic::position: return "position";
        case vertex_semantic::normal: return "normal";
        case vertex_semantic::uv: return "uv";
        case vertex_semantic::color: return "color";
        case vertex_semantic::joints: return "joints";
        case vertex_semantic::weights: return "weights";
    }
    return "unknown";
}

std::string_view to_string(command_type type) {
    switch (type) {
#define PACE_COMMAND_NAME(name) \
    case command_type::name: return #name;
        PACE_COMMAND_LIST(PACE_COMMAND_NAME)
#undef PACE_COMMAND_NAME
        case command_type::count: break;
    }
    return "unknown";
}

std::string_view to_string(stage s) {
    switch (s) {
#define PACE_STAGE_NAME(name) \
    case stage::name: return #name;
        PACE_PROFILE_STAGES(PACE_STAGE_NAME)
#undef PACE_STAGE_NAME
        case stage::count: break;
    }
    return "unknown";
}

}  // namespace pace
