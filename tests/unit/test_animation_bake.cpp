// Baking clips into the bone palette: sampled matrices against ones computed by hand, looping
// and clamped clips, and what the shader's interpolation gives between frames.
#include <gtest/gtest.h>

#include <cmath>

#include "pace/assets/animation_bake.hpp"
#include "pace/assets/lod_generate.hpp"
#include "pace/scenes/figure.hpp"
#include "../support/skinned_column.hpp"

namespace pace {
namespace {

// Joint 1 of the column turned by `degrees` about Z at (0, 1, 0), computed without the skeleton.
glm::mat4 bent(float degrees) {
    const float a = glm::radians(degrees);
    glm::mat4 r(1.0f);
    r[0][0] = std::cos(a), r[0][1] = std::sin(a), r[1][0] = -std::sin(a), r[1][1] = std::cos(a);
    return glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0)) * r * glm::translate(glm::mat4(1.0f), glm::vec3(0, -1, 0));
}

void expect_near(const glm::mat4& a, const glm::mat4& b, float eps = 1e-5f) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], eps) << "column " << c << " row " << r;
}

TEST(animation_bake, the_palette_holds_each_frame_s_joint_matrices) {
    const animated_model column = test::make_column();
    auto p = bake_palette(column.skeleton, column.clips);
    ASSERT_TRUE(p.ok()) << p.err().message;
    EXPECT_EQ(p->width, 6u);  // 3 texels a joint
    ASSERT_EQ(p->clips.size(), 4u);
    EXPECT_EQ(p->clips[0].frames, 60u);  // 2 s at 30 Hz, looping: the frame after the last is the first
    EXPECT_EQ(p->clips[0].first_row, 1u);
    EXPECT_EQ(p->clips[1].first_row, 61u);
    EXPECT_EQ(p->height, 1u + 4u * 60u);
    // The clip table in row 0.
    EXPECT_EQ(p->texels[1], glm::vec4(61.0f, 60.0f, 30.0f, 1.0f));
    // Frame 15 of bend_left is t = 0.5 s: 45 degrees (linear in the key's slerp); frame 30 is 90.
    expect_near(p->frame(0, 15)[1], bent(45.0f));
    expect_near(p->frame(0, 30)[1], bent(90.0f));
    expect_near(p->frame(1, 30)[1], bent(-90.0f));
    expect_near(p->frame(0, 30)[0], glm::mat4(1.0f));
}

TEST(animation_bake, a_looping_clip_wraps_and_a_clamped_one_holds) {
    const animated_model column = test::make_column();
    auto loop = bake_palette(column.skeleton, column.clips);
    ASSERT_TRUE(loop.ok());
    expect_near(loop->at(0, 2.5f)[1], loop->at(0, 0.5f)[1]);
    expect_near(loop->at(0, 1.0f)[1], bent(90.0f));
    // Between frames the shader blends the two linearly: 1/60 s past frame 30 is halfway to 31.
    const glm::mat4 half = 0.5f * (loop->frame(0, 30)[1] + loop->frame(0, 31)[1]);
    expect_near(loop->at(0, 1.0f + 1.0f / 60.0f)[1], half);
    auto clamped = bake_palette(column.skeleton, column.clips, {.loop = false});
    ASSERT_TRUE(clamped.ok());
    EXPECT_EQ(clamped->clips[0].frames, 61u);  // its end included
    expect_near(clamped->at(0, 7.0f)[1], clamped->frame(0, 60)[1]);
}

TEST(animation_bake, step_and_cubic_spline_channels_sample_as_glTF_says) {
    animated_model column = test::make_column();
    animation_channel& c = column.clips[0].channels[0];
    c.interpolation = interpolation::step;
    expect_near(joint_matrices(column.skeleton, &column.clips[0], 0.99f)[1], glm::mat4(1.0f));
    expect_near(joint_matrices(column.skeleton, &column.clips[0], 1.0f)[1], bent(90.0f));
    // Cubic spline with zero tangents: symmetric about the middle of each interval.
    c.interpolation = interpolation::cubic_spline;
    const std::vector<glm::vec4> values = c.values;
    c.values.clear();
    for (const glm::vec4& v : values) c.values.insert(c.values.end(), {glm::vec4(0.0f), v, glm::vec4(0.0f)});
    expect_near(joint_matrices(column.skeleton, &column.clips[0], 0.5f)[1], bent(45.0f), 1e-4f);
    expect_near(joint_matrices(column.skeleton, &column.clips[0], 1.0f)[1], bent(90.0f));
}

TEST(animation_bake, bad_rates_and_oversized_palettes_are_refused) {
    const animated_model column = test::make_column();
    EXPECT_FALSE(bake_palette(column.skeleton, column.clips, {.rate = 0.0f}).ok());
    std::vector<animation_clip> long_clips = column.clips;
    long_clips[0].duration = 20.0f;  // 20,000 rows at 1 kHz
    auto tall = bake_palette(column.skeleton, long_clips, {.rate = 1000.0f});
    ASSERT_FALSE(tall.ok());
    EXPECT_NE(tall.err().message.find("palette rows"), std::string::npos) << tall.err().message;
    EXPECT_FALSE(bake_palette(skeleton{}, column.clips).ok());
}

}  // namespace
}  // namespace pace

namespace pace {
namespace {

TEST(animation_bake, lod_levels_of_a_skinned_mesh_keep_its_skin) {
    const animated_model walker = pacemark::make_walker();
    auto levels = generate_lods(walker.mesh, {.ratios = {0.25f}});
    ASSERT_TRUE(levels.ok()) << levels.err().message;
    ASSERT_EQ(levels->size(), 2u);
    const mesh_data& coarse = (*levels)[1].mesh;
    EXPECT_LT(coarse.indices.size(), walker.mesh.indices.size() / 2);
    // The simplified level indexes the mesh's own vertices, each with its own joints and weights.
    EXPECT_EQ(coarse.joints, walker.mesh.joints);
    EXPECT_EQ(coarse.weights, walker.mesh.weights);
    for (std::uint32_t i : coarse.indices) ASSERT_LT(i, coarse.joints.size());
}

TEST(animation_bake, the_walker_s_weights_sum_to_one_and_its_walk_moves_its_feet) {
    const animated_model walker = pacemark::make_walker();
    for (const glm::vec4& w : walker.mesh.weights) EXPECT_NEAR(w.x + w.y + w.z + w.w, 1.0f, 1e-6f);
    const auto walk = walker.find_clip("walk");
    ASSERT_TRUE(walk.has_value());
    // A quarter of the stride on, the left foot is forward of the right (facing +Z).
    const std::vector<glm::vec3> posed =
        skin_positions(walker.mesh, joint_matrices(walker.skeleton, &walker.clips[*walk], 0.25f));
    float left = -1e9f, right = -1e9f;
    for (std::size_t i = 0; i < posed.size(); ++i)
        if (walker.mesh.positions[i].y < 0.1f) (walker.mesh.positions[i].x > 0 ? left : right) = std::max(walker.mesh.positions[i].x > 0 ? left : right, posed[i].z);
    EXPECT_GT(left, right + 0.3f);
}

}  // namespace
}  // namespace pace
