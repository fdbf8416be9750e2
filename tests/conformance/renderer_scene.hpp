// What the scenes drawn through the renderer share: a database, a renderer and its world pass
// over the kit's backend, and a unit quad to place.
#pragma once

#include <memory>

#include "pace/default_pass.hpp"
#include "pace/renderer.hpp"
#include "pace/scene_database.hpp"
#include "scene.hpp"

namespace pace::conformance {

// One database, renderer and world pass over the kit's backend, for a scene's lifetime;
// `before_world`, if any, runs before the world (a shadow map the world samples).
struct renderer_scene {
    explicit renderer_scene(scene_kit& k, std::unique_ptr<render_pass> before_world = nullptr)
        : db(k.get_backend()), r(k.get_backend(), db, k.width(), k.height()) {
        if (before_world) r.add_pass(std::move(before_world));
        auto p = std::make_unique<default_pass>("world");
        world = p.get();
        r.add_pass(std::move(p));
    }
    scene_database db;
    renderer r;
    default_pass* world = nullptr;
};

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
