#include "pace/assets/mesh_tangents.hpp"

#include <algorithm>
#include <cmath>

namespace pace {

namespace {

// A unit vector perpendicular to n (n unit).
glm::vec3 any_perpendicular(glm::vec3 n) {
    const glm::vec3 axis = std::fabs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(glm::cross(axis, n));
}

// v projected onto the plane of unit n, unit length; zero when v lies along n.
glm::vec3 in_plane(glm::vec3 v, glm::vec3 n) {
    const glm::vec3 p = v - n * glm::dot(n, v);
    const float l = glm::length(p);
    return l > 1e-20f ? p / l : glm::vec3(0.0f);
}

}  // namespace

void fill_tangents(mesh_data& m) {
    const std::size_t n = m.positions.size();
    if (m.tangents.size() == n || m.normals.size() != n || m.uvs.size() != n) return;
    const std::size_t triangles = m.indices.size() / 3;
    // Each triangle's winding in texture space (+1, -1; 0: no area) and its tangent.
    std::vector<float> winding(triangles, 0.0f);
    std::vector<glm::vec3> direction(triangles, glm::vec3(0.0f));
    std::vector<std::uint8_t> seen(n, 0);  // bit 0: a +1 triangle uses the vertex, bit 1: a -1 one
    for (std::size_t t = 0; t < triangles; ++t) {
        const std::uint32_t* c = &m.indices[3 * t];
        if (c[0] >= n || c[1] >= n || c[2] >= n) continue;
        const glm::vec3 e1 = m.positions[c[1]] - m.positions[c[0]], e2 = m.positions[c[2]] - m.positions[c[0]];
        const glm::vec2 d1 = m.uvs[c[1]] - m.uvs[c[0]], d2 = m.uvs[c[2]] - m.uvs[c[0]];
        const float area = d1.x * d2.y - d2.x * d1.y;  // twice the signed area in texture space
        if (area == 0.0f || !std::isfinite(area)) continue;
        winding[t] = area > 0.0f ? 1.0f : -1.0f;
        direction[t] = (e1 * d2.y - e2 * d1.y) * winding[t];  // along increasing u (its length does not matter)
        for (int k = 0; k < 3; ++k) seen[c[k]] |= area > 0.0f ? 1 : 2;
    }
    // Split the vertices both windings share: the mirrored triangles take a copy.
    std::vector<std::uint32_t> copy_of(n, 0);
    for (std::size_t v = 0; v < n; ++v) {
        if (seen[v] != 3) continue;
        copy_of[v] = std::uint32_t(m.positions.size());
        m.positions.push_back(m.positions[v]);
        m.normals.push_back(m.normals[v]);
        m.uvs.push_back(m.uvs[v]);
        if (m.joints.size() == n) m.joints.push_back(m.joints[v]);
        if (m.weights.size() == n) m.weights.push_back(m.weights[v]);
    }
    for (std::size_t t = 0; t < triangles; ++t)
        if (winding[t] < 0.0f)
            for (int k = 0; k < 3; ++k)
                if (std::uint32_t& i = m.indices[3 * t + std::size_t(k)]; i < n && seen[i] == 3) i = copy_of[i];
    // Each corner adds its triangle's tangent in its normal's plane, weighted by its angle.
    const std::size_t total = m.positions.size();
    std::vector<glm::vec3> sum(total, glm::vec3(0.0f));
    std::vector<float> sign(total, 1.0f);
    for (std::size_t t = 0; t < triangles; ++t) {
        if (winding[t] == 0.0f) continue;
        const std::uint32_t* c = &m.indices[3 * t];
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = c[k];
            const glm::vec3 a = m.positions[c[(k + 1) % 3]] - m.positions[v], b = m.positions[c[(k + 2) % 3]] - m.positions[v];
            const glm::vec3 ea = in_plane(a, m.normals[v]), eb = in_plane(b, m.normals[v]);
            const float angle = std::acos(std::clamp(glm::dot(ea, eb), -1.0f, 1.0f));
            sum[v] += in_plane(direction[t], m.normals[v]) * angle;
            sign[v] = winding[t];
        }
    }
    m.tangents.resize(total);
    for (std::size_t v = 0; v < total; ++v) {
        glm::vec3 t = in_plane(sum[v], m.normals[v]);
        if (t == glm::vec3(0.0f)) t = any_perpendicular(m.normals[v]);
        m.tangents[v] = glm::vec4(t, sign[v]);
    }
}

}  // namespace pace
