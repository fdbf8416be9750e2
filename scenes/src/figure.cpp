#include "pace/scenes/figure.hpp"

#include <cmath>
#include <numbers>

namespace pace::pacemark {

namespace {

// Appends the triangles of a closed surface of revolution about a vertical axis through
// `centre`: rings from the bottom pole to the top, radius(t) and height(t) for t in [0, 1].
template <class Radius, class Height>
void add_revolved(mesh_data& m, std::uint32_t submesh, glm::vec3 centre, glm::vec2 scale_xz, std::uint32_t segments,
                  std::uint32_t rings, Radius radius, Height height) {
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    std::vector<glm::vec3> ring_points;
    for (std::uint32_t r = 0; r <= rings; ++r) {
        const float t = float(r) / float(rings);
        for (std::uint32_t s = 0; s < segments; ++s) {
            const float a = 2.0f * std::numbers::pi_v<float> * float(s) / float(segments);
            const float rad = radius(t);
            m.positions.push_back(centre + glm::vec3(std::sin(a) * rad * scale_xz.x, height(t), std::cos(a) * rad * scale_xz.y));
        }
    }
    // Normals from the surface's neighbours (central differences along both directions).
    for (std::uint32_t r = 0; r <= rings; ++r)
        for (std::uint32_t s = 0; s < segments; ++s) {
            const glm::vec3& up = m.positions[base + std::min(r + 1, rings) * segments + s];
            const glm::vec3& down = m.positions[base + (r > 0 ? r - 1 : 0) * segments + s];
            const glm::vec3& left = m.positions[base + r * segments + (s + segments - 1) % segments];
            const glm::vec3& right = m.positions[base + r * segments + (s + 1) % segments];
            glm::vec3 n = glm::cross(right - left, up - down);
            const glm::vec3 p = m.positions[base + r * segments + s];
            if (glm::length(n) < 1e-8f) n = r == 0 ? glm::vec3(0, -1, 0) : glm::vec3(0, 1, 0);  // poles
            n = glm::normalize(n);
            if (glm::dot(n, p - glm::vec3(centre.x, p.y, centre.z)) < 0 && r > 0 && r < rings) n = -n;
            m.normals.push_back(n);
        }
    const auto first = static_cast<std::uint32_t>(m.indices.size());
    for (std::uint32_t r = 0; r < rings; ++r)
        for (std::uint32_t s = 0; s < segments; ++s) {
            const std::uint32_t a = base + r * segments + s, b = base + r * segments + (s + 1) % segments;
            const std::uint32_t c = a + segments, d = b + segments;
            // Counter-clockwise seen from outside: the ring runs anticlockwise seen from above.
            m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
        }
    if (m.submeshes.size() <= submesh) m.submeshes.resize(submesh + 1, {0, 0, submesh});
    // Parts of one submesh are added one after another, so its range only grows at the end.
    submesh_data& sm = m.submeshes[submesh];
    if (sm.index_count == 0) sm.first_index = first;
    sm.index_count += static_cast<std::uint32_t>(m.indices.size()) - first;
}

void add_ellipsoid(mesh_data& m, std::uint32_t submesh, glm::vec3 centre, glm::vec3 radii, std::uint32_t segments,
                   std::uint32_t rings) {
    const float pi = std::numbers::pi_v<float>;
    add_revolved(m, submesh, centre, {radii.x, radii.z}, segments, rings, [=](float t) { return std::sin(pi * t); },
                 [=](float t) { return -radii.y * std::cos(pi * t); });
}

// A vertical cylinder from y0 to y1 with rounded (half-ellipsoid) caps of height `cap`.
void add_limb(mesh_data& m, std::uint32_t submesh, glm::vec2 xz, float y0, float y1, float radius, float cap,
              std::uint32_t segments) {
    const float pi = std::numbers::pi_v<float>;
    const std::uint32_t cap_rings = 3, body_rings = 4, rings = 2 * cap_rings + body_rings;
    auto radius_at = [=](float t) {
        const float r = t * float(rings);
        if (r < float(cap_rings)) return radius * std::sin(0.5f * pi * r / float(cap_rings));
        if (r > float(cap_rings + body_rings)) return radius * std::sin(0.5f * pi * (float(rings) - r) / float(cap_rings));
        return radius;
    };
    auto height_at = [=](float t) {
        const float r = t * float(rings);
        if (r < float(cap_rings)) return y0 + cap - cap * std::cos(0.5f * pi * r / float(cap_rings));
        if (r > float(cap_rings + body_rings)) return y1 - cap + cap * std::cos(0.5f * pi * (float(rings) - r) / float(cap_rings));
        return y0 + cap + (y1 - y0 - 2 * cap) * (r - float(cap_rings)) / float(body_rings);
    };
    add_revolved(m, submesh, {xz.x, 0.0f, xz.y}, {1.0f, 1.0f}, segments, rings, radius_at, height_at);
}

}  // namespace

mesh_data make_figure() {
    mesh_data m;
    m.name = "figure";
    m.materials = {{"skin", {0.86f, 0.70f, 0.58f, 1.0f}, {}},
                   {"shirt", {0.92f, 0.92f, 0.92f, 1.0f}, {}},
                   {"trousers", {0.25f, 0.27f, 0.34f, 1.0f}, {}}};
    // Submesh by submesh, so each material's triangles are one range.
    add_ellipsoid(m, 0, {0.0f, 1.64f, 0.0f}, {0.11f, 0.13f, 0.12f}, 16, 12);  // head
    add_limb(m, 0, {0.27f, 0.0f}, 0.78f, 0.92f, 0.045f, 0.04f, 8);            // hands
    add_limb(m, 0, {-0.27f, 0.0f}, 0.78f, 0.92f, 0.045f, 0.04f, 8);
    add_ellipsoid(m, 1, {0.0f, 1.22f, 0.0f}, {0.21f, 0.30f, 0.13f}, 20, 12);  // torso
    add_limb(m, 1, {0.27f, 0.0f}, 0.90f, 1.46f, 0.055f, 0.05f, 10);           // arms
    add_limb(m, 1, {-0.27f, 0.0f}, 0.90f, 1.46f, 0.055f, 0.05f, 10);
    add_limb(m, 2, {0.1f, 0.0f}, 0.0f, 0.98f, 0.085f, 0.06f, 12);             // legs
    add_limb(m, 2, {-0.1f, 0.0f}, 0.0f, 0.98f, 0.085f, 0.06f, 12);
    add_ellipsoid(m, 2, {0.1f, 0.03f, 0.06f}, {0.06f, 0.035f, 0.11f}, 10, 6);  // feet, forward (+Z)
    add_ellipsoid(m, 2, {-0.1f, 0.03f, 0.06f}, {0.06f, 0.035f, 0.11f}, 10, 6);
    return m;
}

}  // namespace pace::pacemark
