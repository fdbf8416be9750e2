// The hand-written baselines draw exactly the frame the renderer draws, on the same API, so
// comparing their speed with Pace's compares equal work.
#include <gtest/gtest.h>

#include "baseline.hpp"
#include "pace/device/backend_registry.hpp"
#include "pace/gl/gl_backend.hpp"
#include "pace/vk/vk_backend.hpp"
#include "pace/scenes/pacemark_scene.hpp"

namespace pace {
namespace {

class baselines_on : public ::testing::TestWithParam<std::string> {
protected:
    void SetUp() override {
        gl::register_gl_backend();
        vk::register_vk_backend();
    }
};

TEST_P(baselines_on, ideal_and_naive_draw_the_same_image_as_pace) {
    const std::string api = GetParam();
    const std::uint32_t w = 320, h = 180, frame = 40;
    auto made = make_backend(api, {.width = w, .height = h, .context = api == "gl" ? "osmesa" : "", .validation = true, .validate = true});
    ASSERT_TRUE(made.ok()) << made.err().message;
    backend& b = **made;
    auto s = pacemark::scene::create(b, {.instances = 8000, .width = w, .height = h});
    ASSERT_TRUE(s.ok());
    (*s)->set_frame(frame);
    ASSERT_TRUE((*s)->renderer().render().ok());
    auto pace_image = b.read_pixels({});
    ASSERT_TRUE(pace_image.ok());
    const std::uint32_t visible = (*s)->renderer().stats().visible_instances;
    ASSERT_GT(visible, 100u);
    for (auto m : {baselines::mode::ideal, baselines::mode::naive}) {
        SCOPED_TRACE(std::string(baselines::to_string(m)));
        auto base = baselines::make_baseline(api, m, {.instances = 8000, .width = w, .height = h, .validation = true});
        ASSERT_TRUE(base.ok()) << base.err().message;
        ASSERT_TRUE((*base)->render(frame).ok());
        EXPECT_EQ((*base)->visible_instances(), visible);
        EXPECT_EQ((*base)->draw_calls(), m == baselines::mode::ideal ? 6u : 6u * visible);
        auto img = (*base)->read_pixels();
        ASSERT_TRUE(img.ok()) << img.err().message;
        EXPECT_EQ(img->pixels, pace_image->pixels);
        // A second frame (the camera turned) redraws over the first and reads back again.
        ASSERT_TRUE((*base)->render(frame + 30).ok());
        ASSERT_TRUE((*base)->read_pixels().ok());
        EXPECT_EQ((*base)->api_errors(), 0u);
    }
    EXPECT_EQ(b.counters().errors, 0u);
}

INSTANTIATE_TEST_SUITE_P(apis, baselines_on, ::testing::Values("gl", "vk"),
                         [](const auto& info) { return info.param; });

TEST(baselines, an_unknown_backend_or_context_is_named) {
    auto none = baselines::make_baseline("null", baselines::mode::ideal, {});
    ASSERT_FALSE(none.ok());
    EXPECT_NE(none.err().message.find("'null'"), std::string::npos) << none.err().message;
    auto bad = baselines::make_baseline("gl", baselines::mode::naive, {.width = 16, .height = 16, .context = "wayland"});
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.err().message.find("'wayland'"), std::string::npos) << bad.err().message;
    auto no_device = baselines::make_baseline("vk", baselines::mode::ideal, {.width = 16, .height = 16, .device = "no-such-gpu"});
    ASSERT_FALSE(no_device.ok());
    EXPECT_NE(no_device.err().message.find("'no-such-gpu'"), std::string::npos) << no_device.err().message;
}

}  // namespace
}  // namespace pace
