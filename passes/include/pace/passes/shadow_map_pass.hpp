/// \file
/// The shadow-map pass: the scene's depth seen from a directional light, into a depth-only
/// target that later passes sample (thesis 3.3.6: a pass drawing into a target a later pass
/// uses). It queues the jobs whose materials have a "shadow" context pass (usually the
/// depth_only program) through its own render queue, culled against the light's box, so what
/// casts a shadow is the materials' choice. A receiving material (the shadowed program) takes
/// light_view_projection() and depth_texture() in its parameter block.
#pragma once

#include <memory>

#include "pace/device/backend.hpp"
#include "pace/frame/camera.hpp"
#include "pace/frame/material.hpp"
#include "pace/frame/render_pass.hpp"
#include "pace/frame/render_queue.hpp"

namespace pace {

/// A depth-only pass from a directional light into a shadow map.
class shadow_map_pass final : public render_pass {
public:
    /// The light a shadow map is drawn from, and the volume it covers.
    struct light {
        glm::vec3 direction{-0.5f, -1.0f, -0.3f};  ///< the way the light travels, world space
        glm::vec3 centre{0.0f};                    ///< of the region that casts and receives
        float extent = 32.0f;                      ///< the region's half-size: a box of 2 x extent
    };

    /// Makes the size x size depth-only target on `b`, which must outlive the pass; the pass
    /// destroys the target with itself.
    /// With no shadow map: the receiver constants of a light towards `towards_light` that puts
    /// nothing in shadow (every point maps past the far plane); `base_texture` also fills the
    /// map's binding, which is then never read.
    static parameter_block_desc unshadowed_parameters(std::string name, glm::vec3 towards_light, glm::vec4 color,
                                                      float ambient, texture_handle base_texture,
                                                      const sampler_desc& base_sampler = {});
    /// A shadow-map pass of a size x size depth target on `b` for light `l`.
    static result<std::unique_ptr<shadow_map_pass>> create(backend& b, std::uint32_t size, const light& l,
                                                           std::string name = "shadow_map");
    ~shadow_map_pass() override;

    std::uint8_t contexts = material_context::bit(material_context::shadow);  ///< material passes it draws

    std::uint32_t prepare(frame_context& ctx) override;
    void encode(frame_context& ctx) override;
    /// Off, the map is cleared to the far plane each frame: receivers are wholly lit.
    void encode_disabled(frame_context& ctx) override;
    queue_stats stats() const override { return queue_.stats(); }

    /// The depth texture receivers sample.
    texture_handle depth_texture() const { return depth_; }
    /// Texels a side.
    std::uint32_t size() const { return size_; }
    /// The light's camera.
    const camera& light_camera() const { return camera_; }
    /// World to the light's clip space.
    glm::mat4 light_view_projection() const { return camera_.view_projection(); }
    /// The unit vector towards the light (what lighting programs want).
    glm::vec3 towards_light() const { return -glm::normalize(light_.direction); }
    /// A depth bias of about two shadow-map texels of slope, in the map's depth units: enough
    /// against self-shadowing acne on lit faces, small against light leaking under objects.
    float depth_bias() const;

    /// The constants of the shadowed program (shaders/shadowed.frag), std140.
    struct receiver_constants {
        glm::vec4 color{};  ///< the receiver's colour
        glm::vec4 light_direction{};  ///< xyz: towards the light; w: ambient
        glm::mat4 light_view_projection{};  ///< world to the light's clip space
        glm::vec4 shadow{};  ///< x: depth bias; yzw: zero
    };
    /// A parameter block for a material that receives this map's shadows: its colour times
    /// `base_texture` (a 1x1 white texture for none), lit with `ambient`, its shadow filtered
    /// over 3x3 texels (the program's constant radius).
    parameter_block_desc receiver_parameters(std::string name, glm::vec4 color, float ambient, texture_handle base_texture,
                                             const sampler_desc& base_sampler = {}) const;

private:
    shadow_map_pass(std::string name, backend& b, std::uint32_t size, const light& l);

    backend& backend_;
    std::uint32_t size_;
    light light_;
    camera camera_;
    render_target_handle target_;
    texture_handle depth_;
    render_queue queue_;
};

}  // namespace pace
