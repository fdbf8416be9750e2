#include "pace/frame/bounding_sphere.hpp"

#include <algorithm>
#include <cmath>

namespace pace {

bounding_sphere compute_bounding_sphere(std::span<const glm::vec3> points) {
    if (points.empty()) return {};
    // Ritter: start from the two points farthest apart along a sweep, then grow to cover all.
    auto farthest = [&](const glm::vec3& from) {
        std::size_t best = 0;
        float best_d = -1.0f;
        for (std::size_t i = 0; i < points.size(); ++i) {
            const float d = glm::dot(points[i] - from, points[i] - from);
            if (d > best_d) best_d = d, best = i;
        }
        return points[best];
    };
    const glm::vec3 a = farthest(points[0]);
    const glm::vec3 b = farthest(a);
    bounding_sphere s{(a + b) * 0.5f, glm::length(b - a) * 0.5f};
    for (const glm::vec3& p : points) {
        const float d = glm::length(p - s.center);
        if (d > s.radius) {
            const float r = (s.radius + d) * 0.5f;
            s.center += (p - s.center) * ((r - s.radius) / d);
            s.radius = r;
        }
    }
    return s;
}

bounding_sphere transform_sphere(const bounding_sphere& local, const glm::mat4& m) {
    const glm::vec3 c = glm::vec3(m * glm::vec4(local.center, 1.0f));
    const float sx = glm::length(glm::vec3(m[0]));
    const float sy = glm::length(glm::vec3(m[1]));
    const float sz = glm::length(glm::vec3(m[2]));
    return {c, local.radius * std::max({sx, sy, sz})};
}

}  // namespace pace
