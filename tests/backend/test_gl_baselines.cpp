// The hand-written GL baselines draw exactly the frame the renderer draws, so comparing their
// speed with Pace's compares equal work.
#include <gtest/gtest.h>

#include "gl_baselines.hpp"
#include "pace/gl/gl_backend.hpp"
#include "pacemark_scene.hpp"

namespace pace {
namespace {

TEST(gl_baselines, ideal_and_naive_draw_the_same_image_as_pace) {
    const std::uint32_t w = 320, h = 180, frame = 40;
    auto gl = gl::make_gl_backend({.width = w, .height = h, .context = "osmesa", .validation = true});
    ASSERT_TRUE(gl.ok()) << gl.err().message;
    auto s = pacemark::scene::create(**gl, {.instances = 8000, .width = w, .height = h});
    ASSERT_TRUE(s.ok());
    (*s)->set_frame(frame);
    ASSERT_TRUE((*s)->renderer().render().ok());
    auto pace_image = (*gl)->read_pixels({});
    ASSERT_TRUE(pace_image.ok());
    for (auto mode : {baselines::gl_mode::ideal, baselines::gl_mode::naive}) {
        auto b = baselines::gl_baseline::create(mode, {8000, w, h, "osmesa"});
        ASSERT_TRUE(b.ok()) << b.err().message;
        ASSERT_TRUE((*b)->render(frame).ok());
        EXPECT_EQ((*b)->visible_instances(), (*s)->renderer().stats().visible_instances);
        EXPECT_EQ((*b)->draw_calls(), mode == baselines::gl_mode::ideal ? 6u : 6u * (*b)->visible_instances());
        auto img = (*b)->read_pixels();
        ASSERT_TRUE(img.ok());
        EXPECT_EQ(img->pixels, pace_image->pixels) << (mode == baselines::gl_mode::ideal ? "ideal" : "naive");
        EXPECT_EQ((*b)->gl_errors(), 0u);
    }
    EXPECT_EQ((*gl)->counters().errors, 0u);
}

}  // namespace
}  // namespace pace
