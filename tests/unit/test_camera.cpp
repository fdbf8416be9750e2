#include <gtest/gtest.h>

#include <cmath>

#include "pace/frame/camera.hpp"
#include "test_helpers.hpp"

namespace pace {
namespace {

void expect_plane(const plane& p, glm::vec3 n, float d) {
    EXPECT_NEAR(p.normal.x, n.x, 1e-5f);
    EXPECT_NEAR(p.normal.y, n.y, 1e-5f);
    EXPECT_NEAR(p.normal.z, n.z, 1e-5f);
    EXPECT_NEAR(p.d, d, 1e-4f);
}

TEST(frustum, planes_of_a_90_degree_camera_match_hand_computed_ones) {
    const frustum f = test::forward_camera(100.0f).get_frustum();
    const float s = std::sqrt(0.5f);
    // Looking down -Z with 45 degrees to each side: the side planes lean at 45 degrees.
    expect_plane(f.planes[frustum::left], {s, 0, -s}, 0);
    expect_plane(f.planes[frustum::right], {-s, 0, -s}, 0);
    expect_plane(f.planes[frustum::bottom], {0, s, -s}, 0);
    expect_plane(f.planes[frustum::top], {0, -s, -s}, 0);
    expect_plane(f.planes[frustum::near], {0, 0, -1}, -0.1f);   // z <= -0.1
    expect_plane(f.planes[frustum::far], {0, 0, 1}, 100.0f);    // z >= -100
}

TEST(frustum, planes_follow_the_camera_position) {
    camera c;
    c.look_at({5, 0, 0}, {5, 0, -1});
    c.set_perspective(glm::radians(90.0f), 1.0f, 1.0f, 10.0f);
    const frustum f = c.get_frustum();
    expect_plane(f.planes[frustum::near], {0, 0, -1}, -1.0f);
    const float s = std::sqrt(0.5f);
    expect_plane(f.planes[frustum::left], {s, 0, -s}, -5.0f * s);
}

TEST(frustum, sphere_test_accepts_inside_and_straddling_rejects_outside) {
    const frustum f = test::forward_camera(100.0f).get_frustum();
    EXPECT_TRUE(f.intersects({{0, 0, -10}, 1}));
    EXPECT_FALSE(f.intersects({{0, 0, 10}, 1}));       // behind
    EXPECT_FALSE(f.intersects({{0, 0, -102}, 1}));     // past far
    EXPECT_TRUE(f.intersects({{0, 0, -100.5f}, 1}));   // straddles far
    EXPECT_FALSE(f.intersects({{20, 0, -10}, 1}));     // right of the right plane
    EXPECT_TRUE(f.intersects({{10.5f, 0, -10}, 1}));   // straddles the right plane
}

TEST(camera, projection_maps_near_to_zero_and_far_to_one) {
    const camera c = test::forward_camera(100.0f);
    const glm::vec4 n = c.view_projection() * glm::vec4(0, 0, -0.1f, 1);
    const glm::vec4 f = c.view_projection() * glm::vec4(0, 0, -100.0f, 1);
    EXPECT_NEAR(n.z / n.w, 0.0f, 1e-6f);
    EXPECT_NEAR(f.z / f.w, 1.0f, 1e-6f);
}

TEST(bounding_sphere, encloses_every_point) {
    const std::vector<glm::vec3> pts = {{-1, 0, 0}, {1, 0, 0}, {0, 2, 0}, {0, 0, -3}, {0.5f, 0.5f, 0.5f}};
    const bounding_sphere s = compute_bounding_sphere(pts);
    for (const glm::vec3& p : pts) EXPECT_LE(glm::length(p - s.center), s.radius + 1e-5f);
    EXPECT_LT(s.radius, 3.0f);  // never worse than twice the best (about 2.6 here)
}

TEST(bounding_sphere, unit_box_sphere_has_radius_half_sqrt3) {
    std::vector<glm::vec3> pts;
    for (int v = 0; v < 8; ++v) pts.push_back({(v & 1) - 0.5f, ((v >> 1) & 1) - 0.5f, ((v >> 2) & 1) - 0.5f});
    const bounding_sphere s = compute_bounding_sphere(pts);
    EXPECT_NEAR(s.radius, std::sqrt(3.0f) / 2.0f, 1e-5f);
    EXPECT_NEAR(glm::length(s.center), 0.0f, 1e-5f);
}

TEST(bounding_sphere, transform_moves_center_and_scales_radius_by_largest_axis) {
    const glm::mat4 m = glm::scale(glm::translate(glm::mat4(1.0f), {1, 2, 3}), {2, 3, 1});
    const bounding_sphere s = transform_sphere({{1, 0, 0}, 1}, m);
    EXPECT_NEAR(s.center.x, 3.0f, 1e-6f);
    EXPECT_NEAR(s.center.y, 2.0f, 1e-6f);
    EXPECT_NEAR(s.radius, 3.0f, 1e-6f);
}

}  // namespace
}  // namespace pace

namespace pace {
namespace {

TEST(camera, rotation_only_keeps_the_turn_and_drops_the_place) {
    camera c;
    c.look_at({10, -3, 7}, {11, -2.5f, 7.2f});
    c.set_perspective(glm::radians(70.0f), 1.5f, 0.2f, 80.0f);
    const camera r = c.rotation_only();
    EXPECT_EQ(r.position(), glm::vec3(0.0f));
    EXPECT_EQ(r.projection(), c.projection());
    EXPECT_EQ(glm::mat3(r.view()), glm::mat3(c.view()));
    EXPECT_EQ(r.view()[3], glm::vec4(0, 0, 0, 1));
    // A direction looks the same from both: only points move with the camera.
    const glm::vec3 dir = glm::normalize(glm::vec3(1, 0.5f, 0.2f));
    EXPECT_LT(glm::length(glm::mat3(r.view()) * dir - glm::mat3(c.view()) * dir), 1e-6f);
    EXPECT_GT(glm::length(glm::vec3(c.view() * glm::vec4(5, 5, 5, 1)) - glm::vec3(r.view() * glm::vec4(5, 5, 5, 1))), 1.0f);
}

}  // namespace
}  // namespace pace
