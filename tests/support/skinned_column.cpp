#include "skinned_column.hpp"

#include <cmath>

namespace pace::test {

namespace {

glm::vec4 about_z(float degrees) {
    const float a = glm::radians(degrees) * 0.5f;
    return {0.0f, 0.0f, std::sin(a), std::cos(a)};
}

animation_clip turn(const char* name, std::uint32_t node, float degrees) {
    animation_channel c{node, channel_path::rotation, interpolation::linear, {0.0f, 1.0f, 2.0f},
                        {about_z(0.0f), about_z(degrees), about_z(0.0f)}};
    return {name, 2.0f, {c}};
}

}  // namespace

animated_model make_column() {
    animated_model m;
    mesh_data& mesh = m.mesh;
    mesh.name = "column";
    const float h = 0.15f;
    const glm::vec2 corners[4] = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
    for (int ring = 0; ring < 3; ++ring)
        for (const glm::vec2& c : corners) {
            mesh.positions.push_back({c.x, float(ring), c.y});
            mesh.joints.push_back({ring == 2 ? 1 : 0, 0, 0, 0});
            mesh.weights.push_back({1, 0, 0, 0});
        }
    // Four sides per segment, counter-clockwise seen from outside, and the caps.
    for (std::uint32_t ring = 0; ring < 2; ++ring)
        for (std::uint32_t s = 0; s < 4; ++s) {
            const std::uint32_t a = ring * 4 + s, b = ring * 4 + (s + 1) % 4, c = a + 4, d = b + 4;
            mesh.indices.insert(mesh.indices.end(), {a, c, d, a, d, b});
        }
    mesh.indices.insert(mesh.indices.end(), {0, 1, 2, 0, 2, 3, 8, 10, 9, 8, 11, 10});
    mesh.submeshes = {{0, std::uint32_t(mesh.indices.size()), 0}};
    mesh.materials = {{"column", {1, 1, 1, 1}}};
    mesh.normals.assign(mesh.positions.size(), glm::vec3(0, 0, 1));  // facing the camera: lambert reads them
    node_transform root, tip;
    tip.translation = {0, 1, 0};
    m.skeleton.nodes = {{"base", -1, root}, {"tip", 0, tip}};
    m.skeleton.joint_nodes = {0, 1};
    m.skeleton.inverse_bind = {glm::mat4(1.0f), glm::translate(glm::mat4(1.0f), glm::vec3(0, -1, 0))};
    m.clips = {turn("bend_left", 1, 90.0f), turn("bend_right", 1, -90.0f), turn("straight", 1, 0.0f), turn("lean", 0, 45.0f)};
    return m;
}

}  // namespace pace::test
