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

}  // namespace pace::conformance
