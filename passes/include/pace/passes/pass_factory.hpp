/// \file
/// The renderer configuration made real (thesis 3.3.6): the targets and passes of a
/// config::renderer_config created on a backend, in the configuration's order. The caller hands
/// `passes` to a renderer and keeps the rest; release() destroys the targets. A configuration
/// that cannot be made (a backend error, a second world or shadow map) makes nothing.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "pace/device/backend.hpp"
#include "pace/config/renderer_config.hpp"
#include "pace/passes/debug_bounds_pass.hpp"
#include "pace/passes/default_pass.hpp"
#include "pace/passes/overlay_pass.hpp"
#include "pace/passes/post_process_pass.hpp"
#include "pace/frame/render_pass.hpp"
#include "pace/passes/shadow_map_pass.hpp"
#include "pace/passes/sky_box_pass.hpp"

namespace pace {

/// What the factory needs beyond the configuration: the default target's size, a name prefix.
struct pass_factory_options {
    /// the default target: a target's `scale` is of it @{
    std::uint32_t width = 1280, height = 720;
    /// @}
    std::string name_prefix{};                   ///< put before every target's name
    /// The shadow map's light when its pass names no direction, and the half-size of the square
    /// it covers around `light_centre`.
    glm::vec3 light_direction{-0.45f, -1.0f, -0.3f};
    glm::vec3 light_centre{0.0f};  ///< the centre of the square the shadow map covers
    float light_extent = 16.0f;  ///< the half-size of that square
    glm::vec4 world_clear_color{0.1f, 0.1f, 0.1f, 1.0f};  ///< what the world pass clears to
};

/// The passes and targets a configuration made, in the configuration's order.
struct built_passes {
    std::vector<std::unique_ptr<render_pass>> passes{};  ///< every pass, in the configuration's order
    std::vector<render_target_handle> targets{};         ///< the configuration's targets, destroyed by release()
    /// The one world pass (the camera the sky box and debug passes follow), and the first pass of
    /// each other kind, or null: pointers into `passes` (or wherever they are handed on to).
    default_pass* world = nullptr;
    shadow_map_pass* shadow = nullptr;  ///< the first shadow_map pass, or null
    sky_box_pass* sky = nullptr;  ///< the first sky_box pass, or null
    overlay_pass* hud = nullptr;  ///< the first hud pass, or null
    debug_bounds_pass* debug = nullptr;  ///< the first debug_bounds pass, or null
    post_process_pass* post = nullptr;  ///< the first post pass, or null
};

/// Errors name the pass and its line. A configuration needs exactly one world pass and at most
/// one shadow map (the materials sample one).
result<built_passes> build_passes(backend& b, const config::renderer_config& cfg, const pass_factory_options& o);

/// Destroys the passes still held and the targets (a shadow map's pass destroys its own target).
void release(backend& b, built_passes& built);

}  // namespace pace
