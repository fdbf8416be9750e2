/// \file
/// The Pacemark scene (the thesis's benchmark, docs/design.md): N instances of a six-coloured box on
/// a cubic grid around a camera that turns half a degree per frame. Tests and pacemark share it.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "pace/config/renderer_config.hpp"
#include "pace/passes/default_pass.hpp"
#include "pace/frame/instance.hpp"
#include "pace/composite/multi_device.hpp"
#include "pace/frame/renderer.hpp"
#include "pace/frame/scene_database.hpp"
#include "pace/scenes/crowd.hpp"
#include "pace/scenes/showcase.hpp"

namespace pace::pacemark {

/// How the crowd reaches the renderer: submitted once (the default: the renderer's list is kept
/// frame to frame), submitted again every frame (the thesis's loop: the list is cleared and every
/// instance submitted, timed as the resubmit stage, part of the frame), or as an application-owned
/// precompiled list (culled each frame, never keyed or sorted).
enum class submission { once, every_frame, precompiled };

struct scene_config {
    std::uint32_t instances = 8000;
    submission crowd = submission::once;  ///< the pacemark scene's crowd
    std::uint32_t width = 1280;
    std::uint32_t height = 720;
    std::string mesh_path{};  ///< an OBJ or glTF to draw instead of the box; scaled to fit a grid cell
    /// The showcase (thesis 3.3.6's layered frame): the crowd on a square grid on a ground plane,
    /// a camera circling above it, a sky box before the world and a HUD of live figures after it.
    bool showcase = false;
    /// The showcase's passes and targets; empty: showcase_config().
    std::optional<config::renderer_config> passes{};
    /// The crowd scene (crowd.hpp): `instances` agents walking on a ground plane, the figure
    /// (or mesh_path, fitted to 1.8 units tall) through an instance set with LOD levels.
    bool crowd_scene = false;
    bool orbit = false;  ///< the crowd scene's camera circles
    bool lod = true;     ///< the crowd scene: false draws every agent at level 0
    std::vector<float> lod_pixels{};  ///< the crowd scene's thresholds; empty: crowd::options' own
    std::uint32_t impostor_views = 64;
    std::uint32_t impostor_elevations = 3;
    bool animation = true;        ///< the crowd scene's agents play their clips (a skinned agent)
    bool metallic_roughness = false;  ///< the crowd scene's agents drawn with the metallic-roughness programs
    bool show_skeleton = false;   ///< the crowd scene's joints as lines
    float bake_rate = 30.0f;
    std::uint32_t buildings = 0;  ///< the crowd scene's N x N grid of buildings (crowd::options)
    /// One device's part of the Pacemark grid (multi_device.hpp): sort-last, the instances
    /// [n * index / count, n * (index + 1) / count) (neighbouring slabs of the grid); sort-first,
    /// all of them, drawn into its tile only. The grid scene only.
    device_share share{};
};

/// The box: 8 vertices at (+-0.5, +-0.5, +-0.5), one submesh per face (-Z, +Z, -Y, +Y, -X, +X),
/// two counter-clockwise triangles each seen from outside.
mesh_data make_box();
/// The same box with a normal and uvs (0..1 over each face) per vertex, 24 vertices: what lit,
/// textured and shadowed programs draw.
mesh_data make_shaded_box();
/// The six face colours, in submesh order.
glm::vec4 face_color(std::uint32_t face);

/// ceil(cbrt(n)), exactly, for integers.
std::uint32_t grid_side(std::uint32_t instances);
glm::vec3 cell_center(std::uint32_t i, std::uint32_t side);
/// The camera direction at a frame: -Z turned about +Y by 0.5 degrees per frame.
glm::vec3 view_direction(std::uint64_t frame);

class scene {
public:
    static result<std::unique_ptr<scene>> create(backend& b, const scene_config& config);
    ~scene();

    /// Points the camera for `frame` (every rendered frame counts, warm-up included).
    /// With submission::every_frame it also submits the crowd again.
    void set_frame(std::uint64_t frame);
    /// Resizes the renderer and its backend; the cameras' aspect follows from the next set_frame.
    status resize(std::uint32_t width, std::uint32_t height);

    pace::renderer& renderer() { return *renderer_; }
    default_pass& world() { return showcase_ ? showcase_->world() : walkers_ ? walkers_->world() : *world_; }
    pacemark::crowd* get_crowd() { return walkers_.get(); }  // null unless scene_config::crowd_scene
    /// LOD levels the scene's instances may draw at (1 without an instance set).
    std::size_t lod_levels() const { return walkers_ ? walkers_->level_count() : 1; }
    pacemark::showcase* get_showcase() { return showcase_.get(); }  // null unless scene_config::showcase
    sky_box_pass* sky() { return showcase_ ? showcase_->sky() : nullptr; }
    overlay_pass* hud() { return showcase_ ? showcase_->hud() : nullptr; }
    debug_bounds_pass* debug_bounds() { return showcase_ ? showcase_->debug_bounds() : nullptr; }
    /// The HUD panel's corners, pixels from the top-left (everything the HUD draws is inside).
    glm::vec4 hud_panel() const { return showcase_ ? showcase_->hud_panel() : glm::vec4(0.0f); }
    scene_database& database() { return *db_; }
    std::uint32_t side() const { return side_; }
    std::uint32_t triangles_per_instance() const { return triangles_per_instance_; }

private:
    explicit scene(backend& b) : backend_(b) {}
    status build(const scene_config& config);
    status build_crowd(const scene_config& config);

    backend& backend_;
    scene_config config_;
    std::unique_ptr<scene_database> db_;
    std::unique_ptr<pace::renderer> renderer_;
    default_pass* world_ = nullptr;
    std::vector<instance> crowd_;        ///< submission::every_frame: what each frame submits
    submission_list crowd_list_;         ///< submission::precompiled: the precompiled crowd
    std::unique_ptr<pacemark::showcase> showcase_;
    std::unique_ptr<pacemark::crowd> walkers_;
    std::vector<parameter_block_handle> parameters_;
    pipeline_handle pipeline_;
    std::uint32_t side_ = 0;
    std::uint32_t triangles_per_instance_ = 0;
};

/// The scene as one device's part of a frame (multi_device.hpp): config with its share set to
/// `share`, built on `b`.
result<std::unique_ptr<device_part>> make_device_part(backend& b, scene_config config, const device_share& share);

}  // namespace pace::pacemark
