/// \file
/// The showcase (thesis 3.3.6's layered frame, configured from a file): a crowd on a textured
/// ground plane under a sky box, lit by a directional light with a shadow map, drawn into an
/// off-screen target that a post-process pass tone-maps onto the frame, with a HUD of live
/// figures and a debug pass of bounding boxes (off). One instance in 29 is glass (translucent),
/// one in five is coated (a two-pass material: the base, then a blended coat at equal depth). The passes and targets come from
/// a renderer configuration and can be replaced while running: apply() builds the new set
/// first and keeps the running one if anything fails.
#pragma once

#include <memory>
#include <vector>

#include "pace/device/backend.hpp"
#include "pace/config/renderer_config.hpp"
#include "pace/passes/pass_factory.hpp"
#include "pace/frame/renderer.hpp"
#include "pace/frame/scene_database.hpp"

namespace pace::pacemark {

/// The showcase's passes when no configuration is given: shadow map, then sky box, world and
/// debug bounds (off) into the "scene" target, the post pass from it onto the frame, the HUD.
config::renderer_config showcase_config();

class showcase {
public:
    struct options {
        std::uint32_t instances = 8000;
        std::uint32_t width = 1280, height = 720;
    };
    /// `crowd`: the instanced mesh (normals and uvs are filled in where missing), `fit` places it
    /// in a unit cell. The database and renderer must outlive the showcase.
    static result<std::unique_ptr<showcase>> create(backend& b, scene_database& db, renderer& r, const options& o,
                                                    mesh_data crowd, const glm::mat4& fit,
                                                    const config::renderer_config& cfg);
    ~showcase();
    showcase(const showcase&) = delete;
    showcase& operator=(const showcase&) = delete;

    /// Replaces the passes and targets with those of `cfg`. On an error nothing changes: the
    /// running configuration keeps running.
    status apply(const config::renderer_config& cfg);

    /// Circles the camera for `frame` and rebuilds the HUD.
    void set_frame(std::uint64_t frame);
    /// The frame's new size (the renderer was resized): the camera's aspect follows from the next frame.
    void set_size(std::uint32_t width, std::uint32_t height) { options_.width = width, options_.height = height; }

    default_pass& world() { return *now_.built.world; }
    sky_box_pass* sky() { return now_.built.sky; }
    overlay_pass* hud() { return now_.built.hud; }
    debug_bounds_pass* debug_bounds() { return now_.built.debug; }
    shadow_map_pass* shadow_map() { return now_.built.shadow; }
    post_process_pass* post() { return now_.built.post; }
    /// The HUD panel's corners, pixels from the top-left (everything the HUD draws is inside).
    glm::vec4 hud_panel() const { return hud_panel_; }
    std::uint32_t side() const { return side_; }
    /// Turns the pass called `name` on or off; false if there is none.
    bool toggle(std::string_view name);
    /// Extra HUD lines (the window's key legend, the last reload's outcome).
    void set_hud_note(std::string note) { hud_note_ = std::move(note); }

private:
    showcase(backend& b, scene_database& db, renderer& r, const options& o) : backend_(b), db_(db), renderer_(r), options_(o) {}
    status build_fixed(const mesh_data& crowd);

    /// What one configuration makes: its passes (handed to the renderer) and targets, and the
    /// materials' parameter blocks that sample its shadow map.
    struct layout {
        built_passes built{};
        std::vector<parameter_block_handle> parameters{};
        std::vector<std::vector<material_pass>> material_passes{};  ///< per entry of materials_
    };
    result<layout> build(const config::renderer_config& cfg);
    status build_materials(layout& l);
    void release(layout& l);

    backend& backend_;
    scene_database& db_;
    renderer& renderer_;
    options options_;
    std::uint32_t side_ = 1;
    layout now_;
    glm::vec4 hud_panel_{0.0f};
    std::string hud_note_;

    /// Made once: pipelines, textures, the coat's parameters, the materials and meshes.
    struct surface {
        material_handle material{};
        glm::vec4 colour{};
        texture_handle texture{};  ///< white_ when the material has none
        bool glass = false, coated = false;
    };
    std::vector<surface> materials_;
    pipeline_handle shadowed_, glass_, coat_, depth_;
    parameter_block_handle coat_parameters_;
    texture_handle white_, ground_texture_;
    std::vector<texture_handle> textures_;  ///< loaded from the crowd's MTL
};

}  // namespace pace::pacemark
