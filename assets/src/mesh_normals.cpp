#include "pace/assets/mesh_normals.hpp"

namespace pace {

void fill_normals(mesh_data& m) {
    if (m.normals.size() == m.positions.size()) return;
    m.normals.assign(m.positions.size(), glm::vec3(0.0f));
    for (std::size_t i = 0; i + 2 < m.indices.size(); i += 3) {
        const std::uint32_t ia = m.indices[i], ib = m.indices[i + 1], ic = m.indices[i + 2];
        if (ia >= m.positions.size() || ib >= m.positions.size() || ic >= m.positions.size()) continue;
        const glm::vec3 n = glm::cross(m.positions[ib] - m.positions[ia], m.positions[ic] - m.positions[ia]);
        for (std::uint32_t k : {ia, ib, ic}) m.normals[k] += n;
    }
    for (glm::vec3& n : m.normals) n = glm::length(n) > 0.0f ? glm::normalize(n) : glm::vec3(0, 1, 0);
}

}  // namespace pace
