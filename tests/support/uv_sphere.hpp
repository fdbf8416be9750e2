// A UV sphere for the tests: rings from the top pole to the bottom, segments around, a seam of
// doubled vertices where u wraps; normals and Pace's texture coordinates (v up).
#pragma once

#include <cmath>
#include <numbers>

#include "pace/frame/mesh.hpp"

namespace pace::test {

// Radius 1 about the origin, counter-clockwise from outside; the rows at the poles keep only the
// triangle of each segment that has area.
inline mesh_data uv_sphere(std::uint32_t rings, std::uint32_t segments) {
    mesh_data m{.name = "uv_sphere"};
    for (std::uint32_t i = 0; i <= rings; ++i)
        for (std::uint32_t j = 0; j <= segments; ++j) {
            const double theta = std::numbers::pi * double(i) / double(rings), phi = 2.0 * std::numbers::pi * double(j) / double(segments);
            const glm::vec3 p(float(std::sin(theta) * std::sin(phi)), float(std::cos(theta)), float(std::sin(theta) * std::cos(phi)));
            m.positions.push_back(p);
            m.normals.push_back(p);
            m.uvs.push_back({float(j) / float(segments), 1.0f - float(i) / float(rings)});
        }
    for (std::uint32_t i = 0; i < rings; ++i)
        for (std::uint32_t j = 0; j < segments; ++j) {
            const std::uint32_t a = i * (segments + 1) + j, b = a + segments + 1;
            if (i != 0) m.indices.insert(m.indices.end(), {a, b, a + 1});
            if (i + 1 != rings) m.indices.insert(m.indices.end(), {a + 1, b, b + 1});
        }
    return m;
}

}  // namespace pace::test
