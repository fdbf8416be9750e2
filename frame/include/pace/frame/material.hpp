/// \file
/// Materials: what a surface looks like, as the render queue sees it. Each material pass is a
/// pipeline plus a parameter block, for one material context; a render pass draws the material
/// passes of the contexts it is configured for (the world pass "world", a shadow-map pass
/// "shadow"), and pass_count > 1 in one context draws the same instances once per pass, in order.
/// A material with no pass in a render pass's contexts is not queued there: a material without
/// a "shadow" pass casts no shadow. The material's sort id is its 16 bits of the sort key.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pace/base/resource_handles.hpp"

namespace pace {

/// Material contexts, as bits of a mask (at most 8).
namespace material_context {
inline constexpr std::uint8_t world = 0;   ///< what the world, sky and overlay passes draw
inline constexpr std::uint8_t shadow = 1;  ///< depth from the light, for shadow-map passes
inline constexpr std::uint8_t count = 2;  ///< Contexts.
/// The bit of `context` in a mask.
constexpr std::uint8_t bit(std::uint8_t context) { return std::uint8_t(1u << context); }
/// "world" or "shadow"; nullopt for any other name.
std::optional<std::uint8_t> from_name(std::string_view name);
/// The context's name: "world" or "shadow".
std::string_view name(std::uint8_t context);
}  // namespace material_context

/// What a material draws in one material context: a pipeline and a parameter block.
struct material_pass {
    pipeline_handle pipeline{};  ///< what it draws with
    parameter_block_handle parameters{};  ///< its constants and textures
    std::uint8_t context = material_context::world;  ///< the material context it draws in
};

/// A material to add to the scene database: its passes, translucency and sort id.
struct material_desc {
    std::string name{};  ///< debug label
    std::vector<material_pass> passes{};  ///< at least one
    bool translucent = false;           ///< drawn after opaque jobs, back to front
};

/// A material of the scene database.
struct material {
    std::string name{};  ///< debug label
    std::vector<material_pass> passes{};  ///< one per context it draws in
    bool translucent = false;  ///< drawn after opaque jobs, back to front
    std::uint16_t sort_id = 0;  ///< assigned by the scene database, in creation order
    std::uint8_t contexts = 0;  ///< material_context bits of its passes

    /// Passes.
    std::uint32_t pass_count() const { return static_cast<std::uint32_t>(passes.size()); }
};

}  // namespace pace
