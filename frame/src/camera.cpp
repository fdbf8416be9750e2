#include "pace/frame/camera.hpp"

namespace pace {

frustum frustum::from_matrix(const glm::mat4& m) {
    // Rows of the clip matrix (GLM is column-major: m[col][row]).
    auto row = [&](int r) { return glm::vec4(m[0][r], m[1][r], m[2][r], m[3][r]); };
    const glm::vec4 r0 = row(0), r1 = row(1), r2 = row(2), r3 = row(3);
    // Clip-space depth is 0..1, so the near plane is z >= 0 (row 2 alone), not z >= -w.
    const glm::vec4 p[6] = {r3 + r0, r3 - r0, r3 + r1, r3 - r1, r2, r3 - r2};
    frustum f;
    for (int i = 0; i < 6; ++i) {
        const float len = glm::length(glm::vec3(p[i]));
        f.planes[i] = {glm::vec3(p[i]) / len, p[i].w / len};
    }
    return f;
}

bool frustum::intersects(const bounding_sphere& s) const {
    for (const plane& p : planes)
        if (p.distance(s.center) < -s.radius) return false;
    return true;
}

void camera::look_at(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up) {
    position_ = eye;
    view_ = glm::lookAt(eye, target, up);
}

camera camera::rotation_only() const {
    camera c = *this;
    c.view_[3] = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    c.position_ = glm::vec3(0.0f);
    return c;
}

void camera::set_perspective(float fovy, float aspect, float near_plane, float far_plane) {
    near_ = near_plane;
    far_ = far_plane;
    projection_ = glm::perspectiveRH_ZO(fovy, aspect, near_plane, far_plane);
}

void camera::set_orthographic(float left, float right, float bottom, float top, float near_plane, float far_plane) {
    near_ = near_plane;
    far_ = far_plane;
    projection_ = glm::orthoRH_ZO(left, right, bottom, top, near_plane, far_plane);
}

}  // namespace pace
