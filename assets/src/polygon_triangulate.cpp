#include "polygon_triangulate.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace pace {

namespace {

float cross2(glm::vec2 a, glm::vec2 b, glm::vec2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

}  // namespace

bool triangulate_polygon(std::span<const glm::vec3> p, std::vector<std::uint32_t>& out, std::uint64_t& steps_left) {
    const std::size_t n = p.size();
    if (n < 3) return true;
    if (n == 3) {
        out.insert(out.end(), {0u, 1u, 2u});
        return true;
    }
    if (n == 4) {  // the shorter diagonal
        const glm::vec3 d02 = p[2] - p[0], d13 = p[3] - p[1];
        if (glm::dot(d02, d02) < glm::dot(d13, d13)) out.insert(out.end(), {0u, 1u, 2u, 0u, 2u, 3u});
        else out.insert(out.end(), {0u, 1u, 3u, 1u, 2u, 3u});
        return true;
    }
    // The polygon in its own plane: Newell's normal, its largest axis dropped.
    glm::vec3 normal(0.0f);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 a = p[i], b = p[(i + 1) % n];
        normal += glm::vec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    const glm::vec3 m = glm::abs(normal);
    const int drop = m.x >= m.y && m.x >= m.z ? 0 : m.y >= m.z ? 1 : 2;
    const int u = drop == 0 ? 1 : 0, v = drop == 2 ? 1 : 2;
    std::vector<glm::vec2> q(n);
    for (std::size_t i = 0; i < n; ++i) q[i] = {p[i][u], p[i][v]};
    float area = 0.0f;
    for (std::size_t i = 0; i < n; ++i) area += q[i].x * q[(i + 1) % n].y - q[(i + 1) % n].x * q[i].y;
    const float turn = area >= 0.0f ? 1.0f : -1.0f;  // counter-clockwise corners turn left
    bool convex = true;
    for (std::size_t i = 0; i < n && convex; ++i) convex = cross2(q[i], q[(i + 1) % n], q[(i + 2) % n]) * turn >= 0.0f;
    if (convex) {
        for (std::uint32_t i = 1; i + 1 < n; ++i) out.insert(out.end(), {0u, i, i + 1});
        return true;
    }
    // Ear clipping: a corner whose triangle turns the polygon's way and holds no other corner.
    std::vector<std::uint32_t> left(n);
    for (std::uint32_t i = 0; i < n; ++i) left[i] = i;
    const std::size_t first = out.size();
    while (left.size() > 3) {
        bool clipped = false;
        for (std::size_t k = 0; k < left.size() && !clipped; ++k) {
            if (steps_left < left.size()) {
                out.resize(first);
                return false;
            }
            steps_left -= left.size();  // the emptiness test below visits every corner left
            const std::uint32_t a = left[(k + left.size() - 1) % left.size()], b = left[k], c = left[(k + 1) % left.size()];
            if (cross2(q[a], q[b], q[c]) * turn <= 0.0f) continue;
            bool empty = true;
            for (std::uint32_t o : left)
                if (o != a && o != b && o != c && cross2(q[a], q[b], q[o]) * turn >= 0.0f && cross2(q[b], q[c], q[o]) * turn >= 0.0f &&
                    cross2(q[c], q[a], q[o]) * turn >= 0.0f)
                    empty = false;
            if (!empty) continue;
            out.insert(out.end(), {a, b, c});
            left.erase(left.begin() + std::ptrdiff_t(k));
            clipped = true;
        }
        if (!clipped) break;  // no ear (a self-touching outline): the rest as a fan
    }
    for (std::size_t i = 1; i + 1 < left.size(); ++i) out.insert(out.end(), {left[0], left[i], left[i + 1]});
    return true;
}

}  // namespace pace
