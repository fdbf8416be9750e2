// resize(): the default target takes the new size, a target made with a scale follows it and
// keeps its handles, a fixed-size target stays, and what a parameter block samples from a
// scaled target is its new picture.
#include "backend_fixture.hpp"

namespace pace::test {
namespace {

TEST_P(backend_test, resize_rebuilds_the_default_and_scaled_targets_and_keeps_their_handles) {
    EXPECT_EQ(b->default_target_size(), (extent2d{size, size}));
    const render_target_handle half = kit->target({.name = "half", .scale = 0.5f});
    const render_target_handle fixed = kit->target({.name = "fixed", .width = 16, .height = 8});
    const texture_handle half_color = *b->target_texture(half);
    const texture_handle half_depth = *b->target_depth_texture(half);

    ASSERT_TRUE(b->resize(100, 60).ok());
    EXPECT_EQ(b->default_target_size(), (extent2d{100, 60}));
    EXPECT_EQ(*b->target_texture(half), half_color);
    EXPECT_EQ(*b->target_depth_texture(half), half_depth);

    // Red into the half target, then a quad over the whole frame that samples it.
    const glm::vec4 red{1, 0, 0, 1};
    command_stream s;
    kit->begin(s, half, red, clear_color_bit | clear_depth_bit, 50, 30);
    s.end_pass({});
    kit->begin(s, fixed, {0, 1, 0, 1}, clear_color_bit | clear_depth_bit, 16, 8);
    s.end_pass({});
    kit->begin(s, {}, {0, 0, 1, 1}, clear_color_bit | clear_depth_bit, 100, 60);
    kit->draw(s, pipeline("textured", true), color({1, 1, 1, 1}, {{half_color, {}}}), quad(-1, -1, 1, 1));
    s.end_pass({});
    const image_rgba8 frame = run(s);
    ASSERT_EQ(frame.width, 100u);
    ASSERT_EQ(frame.height, 60u);
    EXPECT_EQ(frame.at(50, 30), to_rgba8(red)) << "the quad samples the rebuilt half-size target";
    EXPECT_EQ(frame.at(0, 0), to_rgba8(red));

    auto half_pixels = b->read_pixels(half);
    ASSERT_TRUE(half_pixels.ok());
    EXPECT_EQ(half_pixels->width, 50u);
    EXPECT_EQ(half_pixels->height, 30u);
    auto fixed_pixels = b->read_pixels(fixed);
    ASSERT_TRUE(fixed_pixels.ok());
    EXPECT_EQ(fixed_pixels->width, 16u);
    EXPECT_EQ(fixed_pixels->height, 8u);
}

TEST_P(backend_test, resize_to_a_side_of_zero_or_past_the_limit_is_refused) {
    expect_errors = true;
    EXPECT_FALSE(b->resize(0, 10).ok());
    EXPECT_FALSE(b->resize(20000, 10).ok());
    EXPECT_EQ(b->default_target_size(), (extent2d{size, size}));
    EXPECT_FALSE(b->create_render_target({.name = "both", .width = 4, .height = 4, .scale = 1.0f}).ok());
    EXPECT_FALSE(b->create_render_target({.name = "nan", .scale = std::nanf("")}).ok());
}

}  // namespace
}  // namespace pace::test
