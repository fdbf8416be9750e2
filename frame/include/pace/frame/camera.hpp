/// \file
/// Cameras and frusta. The projection uses depth 0..1 for every backend; frustum planes are
/// extracted from projection * view (Gribb & Hartmann) and point inwards.
#pragma once

#include <array>

#include "pace/frame/bounding_sphere.hpp"

namespace pace {

/// A plane as a normal and a distance, its positive side inside.
struct plane {
    glm::vec3 normal{0.0f};  ///< unit length, towards the inside
    float d = 0.0f;  ///< dot(normal, p) + d >= 0 inside
    /// Signed distance of `p` from the plane, positive inside.
    float distance(const glm::vec3& p) const { return glm::dot(normal, p) + d; }
};

/// The six planes of a camera's view volume.
struct frustum {
    /// The planes, by index into `planes`.
    enum side { left, right, bottom, top, near, far };
    std::array<plane, 6> planes{};  ///< left, right, bottom, top, near, far

    /// The planes of a view-projection matrix (depth 0..1).
    static frustum from_matrix(const glm::mat4& view_projection);
    /// True unless the sphere lies wholly outside one plane (conservative near the corners).
    bool intersects(const bounding_sphere& s) const;
};

/// A view and a projection (depth 0..1), with the frustum culling uses.
class camera {
public:
    /// Places the camera at `eye` looking at `target`.
    void look_at(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up = {0, 1, 0});
    /// A perspective projection, depth 0..1.
    void set_perspective(float fovy_radians, float aspect, float near_plane, float far_plane);
    /// An orthographic projection, depth 0..1.
    void set_orthographic(float left, float right, float bottom, float top, float near_plane, float far_plane);

    /// World to view.
    const glm::mat4& view() const { return view_; }
    /// View to clip.
    const glm::mat4& projection() const { return projection_; }
    /// World to clip.
    glm::mat4 view_projection() const { return projection_ * view_; }
    /// The eye, in world space.
    const glm::vec3& position() const { return position_; }
    /// The near plane's distance.
    float near_plane() const { return near_; }
    /// The far plane's distance.
    float far_plane() const { return far_; }
    /// The view volume's planes.
    frustum get_frustum() const { return frustum::from_matrix(view_projection()); }
    /// The same camera turned the same way, at the origin: its view keeps only the rotation (a
    /// sky box drawn with it stays around the viewer wherever the viewer goes).
    camera rotation_only() const;

private:
    glm::mat4 view_{1.0f};
    glm::mat4 projection_{1.0f};
    glm::vec3 position_{0.0f};
    float near_ = 0.1f;
    float far_ = 100.0f;
};

}  // namespace pace
