// What the scenes drawn through the renderer share: a database, a renderer and its world pass
// over the kit's backend, and a unit quad to place.
#pragma once

#include <cmath>
#include <memory>

#include "pace/assets/impostor_bake.hpp"
#include "pace/frame/instance.hpp"
#include "pace/passes/default_pass.hpp"
#include "pace/frame/renderer.hpp"
#include "pace/frame/scene_database.hpp"
#include "scene.hpp"

namespace pace::conformance {

// One database, renderer and world pass over the kit's backend, for a scene's lifetime;
// `before_world`, if any, runs before the world (a shadow map the world samples).
struct renderer_scene {
    explicit renderer_scene(scene_kit& k, std::unique_ptr<render_pass> before_world = nullptr)
        : kit(k), db(k.get_backend()), r(k.get_backend(), db, k.width(), k.height()) {
        r.set_culling(k.culling());
        r.set_occlusion(k.occlusion());
        if (before_world) r.add_pass(std::move(before_world));
        auto p = std::make_unique<default_pass>("world");
        world = p.get();
        r.add_pass(std::move(p));
    }
    ~renderer_scene() {
        kit.note_renderer();
        kit.note_gpu_sets(r.stats().gpu_sets);
    }
    scene_kit& kit;
    scene_database db;
    renderer r;
    default_pass* world = nullptr;
};

// A renderer's first frame's visible instances per LOD level: the renderer's count and, where
// sets were culled on the GPU, the device's once the frame is done (the renderer's own count of
// those comes a few frames late, so in a first frame it has none of them).
// The instances a renderer's latest frame drew: its count and the device's of the GPU-culled
// sets and lists (waiting for it); noted in the kit with the frame's GPU sets and hidden instances.
inline result<std::uint32_t> drawn_instances(renderer& r, scene_kit& k) {
    k.note_renderer();
    k.note_gpu_sets(r.stats().gpu_sets);
    std::uint32_t drawn = r.stats().visible_instances;
    if (r.stats().gpu_sets == 0) return drawn;
    auto counts = r.latest_gpu_counts();
    if (!counts) return counts.err();
    k.note_occluded(counts->occluded);
    // The renderer's count of the GPU-culled is a few frames late: the device's replaces it.
    return drawn - r.stats().gpu_visible_instances + counts->visible();
}

inline result<std::array<std::uint32_t, max_lod_levels>> drawn_levels(renderer& r) {
    std::array<std::uint32_t, max_lod_levels> levels = r.stats().lod_instances;
    if (r.stats().gpu_sets == 0) return levels;
    if (r.frame_index() != 1) return make_error(log_code::invalid_argument, "drawn_levels: not the renderer's first frame");
    auto counts = r.latest_gpu_counts();
    if (!counts) return counts.err();
    for (std::uint32_t l = 0; l < max_lod_levels; ++l) levels[l] += counts->lod_instances[l];
    return levels;
}

// One instance of `atlas`'s impostor with `parameters` (an impostor material's), seen from
// `azimuth` degrees about its axis, orthographic over its quad, on a dark grey clear.
inline result<image_rgba8> draw_impostor_view(scene_kit& k, const impostor_atlas& atlas, const parameter_block_desc& parameters, float azimuth) {
    renderer_scene rs(k);
    const pipeline_handle p = k.pipeline(atlas.pipeline());
    auto params = k.get_backend().create_parameter_block(parameters);
    if (!params) return params.err();
    auto m = rs.db.add_material({.name = "impostor", .passes = {{p, *params}}});
    if (!m) return m.err();
    auto quad = rs.db.add_mesh(atlas.quad(), std::span(&*m, 1));
    if (!quad) return quad.err();
    rs.r.submit(instance(*quad, glm::mat4(1.0f)));
    const std::vector<glm::vec3>& corners = atlas.quad().positions;
    const float half_width = corners[1].x, lo = corners[0].y, hi = corners[2].y, centre = atlas.centre_height();
    const glm::vec3 axis(0.0f, centre, 0.0f);
    const float a = glm::radians(azimuth);
    rs.world->clear_color = {0.1f, 0.1f, 0.1f, 1.0f};
    rs.world->camera.look_at(axis + glm::vec3(std::sin(a), 0.0f, std::cos(a)) * 4.0f, axis);
    rs.world->camera.set_orthographic(-half_width, half_width, lo, hi, 0.5f, 8.0f);
    status st = rs.r.render();
    auto img = st ? k.read() : result<image_rgba8>(st.err());
    (void)k.get_backend().finish();
    (void)k.get_backend().destroy(*params);
    return img;
}

// A unit quad in the z = 0 plane facing +z.
inline mesh_data unit_quad() {
    mesh_data m;
    m.name = "quad";
    m.positions = {{-0.5f, -0.5f, 0.0f}, {0.5f, -0.5f, 0.0f}, {0.5f, 0.5f, 0.0f}, {-0.5f, 0.5f, 0.0f}};
    m.indices = {0, 1, 2, 0, 2, 3};
    m.submeshes = {{0, 6, 0}};
    m.materials = {{"quad"}};
    return m;
}

// The translucent scenes' pipelines over the unit quad (flat_color, culling nothing): opaque,
// and alpha-blended with the depth test but no depth write.
// The shadow scenes (shadow_map, skinned_shadow): a ground quad lit along (-1, -1, 0) with the
// shadowed program, seen from straight above, orthographic over x, z in [-2, 2]: 16 pixels a
// unit, screen x = world x, row 0 at z = +2.
inline constexpr float shadow_ambient = 0.25f;
inline const glm::vec4 ground_colour{0.9f, 0.9f, 0.9f, 1.0f};

// An up-facing surface of colour c, `lit_fraction` of it in the light (at 45 degrees).
inline rgba8 lit(glm::vec4 c, float lit_fraction) {
    const float n_dot_l = std::sqrt(0.5f);
    return to_rgba8(glm::vec4(glm::vec3(c) * (shadow_ambient + (1.0f - shadow_ambient) * n_dot_l * lit_fraction), 1.0f));
}

// The pixel (memory order) over world (x, z).
inline std::uint32_t column_of(float x) { return std::uint32_t((x + 2.0f) * 16.0f); }
inline std::uint32_t row_of(float z) { return std::uint32_t((2.0f - z) * 16.0f); }

inline mesh_data ground_quad(float half) {
    mesh_data m{.name = "ground"};
    m.positions = {{-half, 0, -half}, {-half, 0, half}, {half, 0, half}, {half, 0, -half}};
    m.normals.assign(4, {0, 1, 0});
    m.uvs = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
    m.indices = {0, 1, 2, 0, 2, 3};
    m.submeshes = {{0, 6, 0}};
    m.materials = {{"ground"}};
    return m;
}

struct glass_pipelines {
    pipeline_handle opaque, blended;
};
inline glass_pipelines make_glass_pipelines(scene_kit& k) {
    const vertex_format format = interleaved_format(unit_quad());
    return {k.pipeline({.name = "conformance.opaque", .program = "flat_color", .format = format, .cull = cull_mode::none}),
            k.pipeline({.name = "conformance.blended", .program = "flat_color", .format = format, .cull = cull_mode::none,
                        .depth_test = true, .depth_write = false, .blend = blend_mode::alpha})};
}

}  // namespace pace::conformance
