#include <gtest/gtest.h>

#include <cmath>

#include "pace/device/null_backend.hpp"
#include "pace/scenes/pacemark_scene.hpp"

namespace pace {
namespace {

using namespace pace::pacemark;

TEST(pacemark, grid_side_is_the_integer_cube_root_rounded_up) {
    EXPECT_EQ(grid_side(1), 1u);
    EXPECT_EQ(grid_side(8000), 20u);
    EXPECT_EQ(grid_side(8001), 21u);
    EXPECT_EQ(grid_side(1000), 10u);
    EXPECT_EQ(grid_side(999), 10u);
    EXPECT_EQ(grid_side(1000000), 100u);
}

TEST(pacemark, cells_are_centred_two_units_apart) {
    EXPECT_EQ(cell_center(0, 20), glm::vec3(-19, -19, -19));
    EXPECT_EQ(cell_center(1, 20), glm::vec3(-17, -19, -19));
    EXPECT_EQ(cell_center(20, 20), glm::vec3(-19, -17, -19));
    EXPECT_EQ(cell_center(400, 20), glm::vec3(-19, -19, -17));
    EXPECT_EQ(cell_center(7999, 20), glm::vec3(19, 19, 19));
}

TEST(pacemark, camera_turns_half_a_degree_per_frame) {
    const glm::vec3 d0 = view_direction(0);
    EXPECT_EQ(d0, glm::vec3(0, 0, -1));
    const glm::vec3 d180 = view_direction(180);  // 90 degrees: looking down -X
    EXPECT_NEAR(d180.x, -1.0f, 1e-6f);
    EXPECT_NEAR(d180.z, 0.0f, 1e-6f);
}

TEST(pacemark, box_faces_are_counter_clockwise_seen_from_outside) {
    const mesh_data box = make_box();
    ASSERT_EQ(box.positions.size(), 8u);
    ASSERT_EQ(box.submeshes.size(), 6u);
    const glm::vec3 outward[6] = {{0, 0, -1}, {0, 0, 1}, {0, -1, 0}, {0, 1, 0}, {-1, 0, 0}, {1, 0, 0}};
    for (std::uint32_t f = 0; f < 6; ++f) {
        const submesh_data& sm = box.submeshes[f];
        ASSERT_EQ(sm.index_count, 6u);
        for (std::uint32_t t = 0; t < 2; ++t) {
            const glm::vec3 a = box.positions[box.indices[sm.first_index + 3 * t]];
            const glm::vec3 b = box.positions[box.indices[sm.first_index + 3 * t + 1]];
            const glm::vec3 c = box.positions[box.indices[sm.first_index + 3 * t + 2]];
            const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
            EXPECT_NEAR(glm::dot(n, outward[f]), 1.0f, 1e-6f) << "face " << f << " triangle " << t;
        }
    }
    EXPECT_EQ(box.materials[0].diffuse, glm::vec4(0.9f, 0.2f, 0.2f, 1.0f));
    EXPECT_EQ(box.materials[5].diffuse, glm::vec4(0.9f, 0.2f, 0.9f, 1.0f));
}

TEST(pacemark, frame_zero_at_8000_instances_sees_932_and_draws_6) {
    auto b = make_null_backend();
    auto s = scene::create(*b, {});
    ASSERT_TRUE(s.ok()) << s.err().message;
    ASSERT_TRUE((*s)->renderer().render().ok());
    EXPECT_EQ((*s)->renderer().stats().visible_instances, 932u);
    EXPECT_EQ((*s)->renderer().last_stream().counts().draws, 6u);
    EXPECT_EQ((*s)->renderer().last_stream().counts().instances, 932u * 6);
    EXPECT_EQ(b->counters().errors, 0u);
}

TEST(pacemark, frustum_count_agrees_with_a_brute_force_sphere_test) {
    // Independent of the queue: every cell against the six planes, straight from the camera.
    auto b = make_null_backend();
    auto s = scene::create(*b, {});
    ASSERT_TRUE(s.ok());
    for (std::uint64_t frame : {0u, 45u, 90u}) {
        (*s)->set_frame(frame);
        const frustum f = (*s)->world().camera.get_frustum();
        std::uint32_t visible = 0;
        for (std::uint32_t i = 0; i < 8000; ++i) visible += f.intersects({cell_center(i, 20), std::sqrt(3.0f) / 2.0f});
        ASSERT_TRUE((*s)->renderer().render().ok());
        EXPECT_EQ((*s)->renderer().stats().visible_instances, visible) << "frame " << frame;
        if (frame == 0) {
            EXPECT_EQ(visible, 932u);
        }
    }
}

TEST(pacemark, same_frame_gives_the_same_stream_hash) {
    auto b1 = make_null_backend(), b2 = make_null_backend();
    auto s1 = scene::create(*b1, {.instances = 3000});
    auto s2 = scene::create(*b2, {.instances = 3000});
    ASSERT_TRUE(s1.ok() && s2.ok());
    (*s1)->set_frame(30);
    (*s2)->set_frame(30);
    ASSERT_TRUE((*s1)->renderer().render().ok());
    ASSERT_TRUE((*s2)->renderer().render().ok());
    EXPECT_EQ((*s1)->renderer().last_stream().hash(), (*s2)->renderer().last_stream().hash());
    (*s2)->set_frame(31);
    ASSERT_TRUE((*s2)->renderer().render().ok());
    EXPECT_NE((*s1)->renderer().last_stream().hash(), (*s2)->renderer().last_stream().hash());
}

TEST(pacemark, missing_mesh_is_reported_with_its_path) {
    auto b = make_null_backend();
    auto s = scene::create(*b, {.instances = 10, .mesh_path = "/nonexistent/crowd.obj"});
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.err().message, "/nonexistent/crowd.obj: cannot open the OBJ: no such file");
}

}  // namespace
}  // namespace pace
