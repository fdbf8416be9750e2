// pace-tangent-meshes OUT.json: meshes whose tangents Pace generates (fill_tangents), written
// corner by corner (position, normal, uv, Pace's tangent) for mikktspace.mjs to compare with the
// MikkTSpace reference: a UV sphere (a seam, poles of degenerate texture triangles), a strip
// whose texture coordinates mirror halfway (a split seam) and a plane of sheared coordinates.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>

#include <nlohmann/json.hpp>

#include "pace/assets/mesh_tangents.hpp"
#include "../support/uv_sphere.hpp"

namespace {

using pace::mesh_data;

// A bumpy strip: x in [0, 2], u = x up to 1 then 2 - x (mirrored), heights in z for curved normals.
mesh_data mirrored_strip() {
    mesh_data m{.name = "mirrored_strip"};
    const int n = 8;
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= 2; ++j) {
            const float x = 2.0f * float(i) / n, y = float(j) * 0.5f, z = 0.15f * std::sin(3.0f * x) * std::cos(2.0f * y);
            m.positions.push_back({x, y, z});
            const glm::vec3 dx(1, 0, 0.45f * std::cos(3.0f * x) * std::cos(2.0f * y)), dy(0, 1, -0.3f * std::sin(3.0f * x) * std::sin(2.0f * y));
            m.normals.push_back(glm::normalize(glm::cross(dx, dy)));
            m.uvs.push_back({x <= 1.0f ? x : 2.0f - x, y});
        }
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < 2; ++j) {
            const auto a = std::uint32_t(i * 3 + j), b = a + 3;
            m.indices.insert(m.indices.end(), {a, b, b + 1, a, b + 1, a + 1});
        }
    return m;
}

// A plane whose texture coordinates shear: u = x + 0.4 y, v = y (tangent and bitangent not perpendicular).
mesh_data sheared_plane() {
    mesh_data m{.name = "sheared_plane"};
    const int n = 4;
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
            const float x = float(i) / n, y = float(j) / n;
            m.positions.push_back({x, y, 0.0f});
            m.normals.push_back({0, 0, 1});
            m.uvs.push_back({x + 0.4f * y, y});
        }
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const auto a = std::uint32_t(i * (n + 1) + j), b = a + std::uint32_t(n + 1);
            m.indices.insert(m.indices.end(), {a, b, b + 1, a, b + 1, a + 1});
        }
    return m;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) return std::fprintf(stderr, "usage: pace-tangent-meshes OUT.json\n"), 2;
    nlohmann::json out = nlohmann::json::array();
    for (mesh_data m : {pace::test::uv_sphere(12, 24), mirrored_strip(), sheared_plane()}) {
        pace::fill_tangents(m);
        nlohmann::json corners = nlohmann::json::array();
        for (std::uint32_t i : m.indices) {
            const glm::vec3 p = m.positions[i], n = m.normals[i];
            const glm::vec2 uv = m.uvs[i];
            const glm::vec4 t = m.tangents[i];
            corners.push_back({p.x, p.y, p.z, n.x, n.y, n.z, uv.x, uv.y, t.x, t.y, t.z, t.w});
        }
        out.push_back({{"name", m.name}, {"corners", corners}});
    }
    std::ofstream(argv[1]) << out.dump();
    return 0;
}
