/// \file
/// The renderer configuration (thesis 3.3.6: a renderer is a list of passes, some drawing into
/// targets later passes use), read from JSON:
/// 
///   { "targets": [ { "name": "scene", "scale": 1.0, "format": "rgba8" } ],
///     "passes":  [ { "type": "shadow_map", "size": 2048, "direction": [-0.5, -1, -0.3] },
///                  { "type": "sky_box", "name": "sky", "target": "scene", "zenith": [0.2, 0.4, 0.8, 1] },
///                  { "type": "world", "target": "scene", "clear": ["depth"], "contexts": ["world"] },
///                  { "type": "post", "source": "scene", "exposure": 1.2 },
///                  { "type": "hud", "enabled": true } ] }
/// 
/// Pass types: sky_box, world, hud, clear, debug_bounds, shadow_map, post. The world and
/// shadow_map passes draw the material passes of their "contexts" (material contexts: world,
/// shadow; the defaults ["world"] and ["shadow"]). Every key is checked: an unknown key or pass type, a
/// value of the wrong kind, a target that does not exist, a duplicate name is an error naming the
/// key or value and its line ("config.json:7: pass 2: unknown key 'colour'"), as is malformed
/// JSON. A configuration that fails to load changes nothing.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pace/base/math.hpp"
#include "pace/base/result.hpp"
#include "pace/device/texture.hpp"

namespace pace::config {

/// A render target a configuration declares: its name, size or scale and format.
struct target_config {
    std::string name{};  ///< what passes call it
    /// pixels; zero: `scale` of the default target @{
    std::uint32_t width = 0, height = 0;
    /// @}
    float scale = 1.0f;  ///< of the default target, when width and height are zero
    texture_format format = texture_format::rgba8;  ///< its colour format
    int line = 0;  ///< the line of the file that declares it, for messages
};

/// The pass types, once: the enumeration, the names the file spells, the reader's messages and
/// the list of known types come from here; pass_factory.cpp's switch makes each (a type it misses
/// does not compile: -Wswitch under -Werror).
#define PACE_PASS_TYPES(X) X(sky_box) X(world) X(hud) X(clear) X(debug_bounds) X(shadow_map) X(post)

#define PACE_PASS_TYPE_ENUM(name) name,
/// The kinds of pass a configuration may declare (PACE_PASS_TYPES).
enum class pass_type { PACE_PASS_TYPES(PACE_PASS_TYPE_ENUM) };
#undef PACE_PASS_TYPE_ENUM
/// The type's name as the file spells it ("sky_box").
std::string_view to_string(pass_type t);
/// Every type's name, separated by `separator` and the last by `last` ("a, b or c").
std::string pass_type_names(std::string_view separator = ", ", std::string_view last = ", ");

/// A pass a configuration declares: its type, name, target and the options of its type.
struct pass_config {
    pass_type type = pass_type::world;  ///< what kind of pass
    std::string name{};       ///< defaults to the type's name
    bool enabled = true;  ///< a disabled pass encodes nothing
    std::string target{};     ///< empty: the default target; else a name from `targets`
    std::optional<std::uint32_t> clear_flags{};  ///< "clear": ["color", "depth"]; unset: the pass's default
    std::optional<glm::vec4> clear_color{};  ///< unset: the pass's default
    /// sky_box only: the sky's colours overhead, at the horizon and below @{
    std::optional<glm::vec4> zenith{}, horizon{}, ground{};
    /// @}
    /// debug_bounds only: the wire boxes' colour
    std::optional<glm::vec4> color{};
    /// world and shadow_map: the material_context bits it draws
    std::optional<std::uint8_t> contexts{};
    /// shadow_map only: the map's size in texels, and the way the light travels
    std::optional<std::uint32_t> size{};
    std::optional<glm::vec3> direction{};  ///< the way the light travels
    /// post only: the target it reads (required), and its settings
    std::string source{};
    /// post only: its settings @{
    std::optional<float> exposure{}, glow_strength{}, glow_threshold{}, glow_step{};
    /// @}
    int line = 0;  ///< the line of the file that declares it, for messages
};

/// A renderer configuration: its targets and its passes in order.
struct renderer_config {
    std::vector<target_config> targets{};  ///< in the file's order
    std::vector<pass_config> passes{};  ///< in drawing order
    /// The target named `name`, or null.
    const target_config* find_target(std::string_view name) const;
    /// The pass named `name`, or null.
    const pass_config* find_pass(std::string_view name) const;
};

/// A configuration nests four levels (object, passes, pass, colour); deeper is a mistake.
inline constexpr int max_config_depth = 32;

/// `source` names the text in errors (a path, usually). Every number must be finite and in its
/// option's range; text over max_config_bytes or nested past max_config_depth is refused.
result<renderer_config> parse_renderer_config(std::string_view text, std::string_view source = "config");
/// Reads and parses the file at `path` (at most max_config_bytes).
result<renderer_config> load_renderer_config(const std::string& path);

}  // namespace pace::config
