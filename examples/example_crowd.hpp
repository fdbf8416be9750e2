// The crowd the window examples draw: boxes walking in rings on a plane, lit, tinted one by
// one, updated in place every frame. The rings are spaced so that no two boxes overlap: the
// frame is then the same on every backend, to the bit.
#pragma once

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include <pace/pace.hpp>

namespace example {

// A unit box standing on y = 0, a normal per face.
inline pace::mesh_data box() {
    pace::mesh_data m{.name = "box"};
    const glm::vec3 n[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const glm::vec3& f : n) {
        const glm::vec3 u = std::abs(f.y) > 0.5f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        const glm::vec3 v = glm::cross(f, u);
        const auto base = std::uint32_t(m.positions.size());
        for (const glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
            m.positions.push_back(0.25f * (f + c.x * u + c.y * v) + glm::vec3(0, 0.25f, 0));
            m.normals.push_back(f);
        }
        for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
    }
    m.submeshes = {{0, std::uint32_t(m.indices.size()), 0}};
    return m;
}

class crowd {
public:
    // Makes the box's material and mesh, a set of `agents` and the world pass on `r`.
    pace::status build(pace::backend& b, pace::scene_database& db, pace::renderer& r, std::uint32_t agents) {
        const pace::mesh_data mesh = box();
        auto pipeline = b.create_pipeline({.name = "example.lambert", .program = "lambert", .format = pace::interleaved_format(mesh)});
        if (!pipeline) return pipeline.err();
        const glm::vec4 constants[2] = {{1, 1, 1, 1}, glm::vec4(glm::normalize(glm::vec3(0.4f, 0.8f, 0.45f)), 0.3f)};
        pace::parameter_block_desc pd{.name = "example.white"};
        pd.set_constants(constants);
        auto params = b.create_parameter_block(pd);
        if (!params) return params.err();
        auto material = db.add_material({.name = "white", .passes = {{*pipeline, *params}}});
        if (!material) return material.err();
        auto box_mesh = db.add_mesh(mesh, std::span(&*material, 1));
        if (!box_mesh) return box_mesh.err();
        auto set = pace::instance_set::create(db, {.levels = {{.mesh = *box_mesh}}});
        if (!set) return set.err();
        set_ = std::make_unique<pace::instance_set>(std::move(*set));
        // Ring k (radius 2 + spacing * k) holds as many agents as fit spacing apart.
        for (std::uint32_t i = 0, ring = 0; i < agents; ++ring) {
            const float radius = 2.0f + spacing * float(ring);
            const auto fit = std::uint32_t(6.2831853f * radius / spacing);
            for (std::uint32_t j = 0; j < fit && i < agents; ++j, ++i) placement_.push_back({radius, 6.2831853f * float(j) / float(fit), ring % 2 ? 1.0f : -1.0f});
        }
        for (std::uint32_t i = 0; i < agents; ++i) {
            const float hue = float(i % 7) / 7.0f;
            set_->add({.tint = pace::pack_tint({0.5f + 0.5f * std::sin(6.28f * hue), 0.6f, 0.5f + 0.5f * std::cos(6.28f * hue), 1})});
        }
        world_ = &static_cast<pace::default_pass&>(r.add_pass(std::make_unique<pace::default_pass>("world")));
        world_->clear_color = {0.55f, 0.7f, 0.85f, 1.0f};
        r.submit(*set_);
        return {};
    }

    // Moves every agent along its circle and the camera to the frame's aspect.
    void update(std::uint64_t frame, pace::extent2d size) {
        std::span<glm::vec3> positions = set_->positions();
        std::span<glm::quat> rotations = set_->rotations();
        const float t = 0.02f * float(frame);
        for (std::uint32_t i = 0; i < set_->size(); ++i) {
            const ring_place& p = placement_[i];
            const float a = p.angle + t * p.direction * 4.0f / p.radius;  // walking speed the same on every ring
            positions[i] = {p.radius * std::cos(a), 0.0f, p.radius * std::sin(a)};
            rotations[i] = glm::angleAxis(-a, glm::vec3(0, 1, 0));
        }
        world_->camera.look_at({0, 14, 26}, {0, 0, 0});
        world_->camera.set_perspective(glm::radians(60.0f), float(size.width) / float(size.height), 0.1f, 100.0f);
    }

private:
    static constexpr float spacing = 0.8f;  // over a box's diagonal (0.71): neighbours never touch
    struct ring_place {
        float radius, angle, direction;
    };
    std::vector<ring_place> placement_;
    std::unique_ptr<pace::instance_set> set_;
    pace::default_pass* world_ = nullptr;
};

}  // namespace example
