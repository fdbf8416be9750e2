#include "pace/device/instance_record.hpp"

#include <algorithm>
#include <cmath>

namespace pace {

glm::mat4 to_matrix(const instance_record& record) {
    glm::mat4 m(1.0f);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) m[c][r] = record.rows[r][c];
    return m;
}

std::uint32_t pack_tint(const glm::vec4& color) {
    std::uint32_t out = 0;
    for (int c = 0; c < 4; ++c) {
        const float v = std::clamp(color[c], 0.0f, 1.0f);
        out |= std::uint32_t(std::lround(v * 255.0f)) << (8 * c);
    }
    return out;
}

glm::vec4 unpack_tint(std::uint32_t tint) {
    glm::vec4 out;
    for (int c = 0; c < 4; ++c) out[c] = float((tint >> (8 * c)) & 0xffu) / 255.0f;
    return out;
}

}  // namespace pace
