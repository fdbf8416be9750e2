// The showcase frame (sky box, world, HUD) draws the same on gl and vk, and turning a pass off
// changes exactly what that pass drew.
#include <gtest/gtest.h>

#include "pace/backend_registry.hpp"
#include "pace/compare/image_diff.hpp"
#include "pace/gl/gl_backend.hpp"
#include "pace/vk/vk_backend.hpp"
#include "pacemark_scene.hpp"

namespace pace {
namespace {

constexpr std::uint32_t w = 320, h = 180;

struct showcase_run {
    std::unique_ptr<backend> b;
    std::unique_ptr<pacemark::scene> s;
};

showcase_run open_showcase(const std::string& api) {
    gl::register_gl_backend();
    vk::register_vk_backend();
    auto b = make_backend(api, {.width = w, .height = h, .validation = true, .gpu_timers = false});
    EXPECT_TRUE(b.ok()) << b.err().message;
    if (!b) return {};
    auto s = pacemark::scene::create(**b, {.instances = 2000, .width = w, .height = h, .showcase = true});
    EXPECT_TRUE(s.ok()) << s.err().message;
    if (!s) return {};
    return {std::move(*b), std::move(*s)};
}

image_rgba8 frame(showcase_run& r, std::uint64_t f) {
    r.s->set_frame(f);
    EXPECT_TRUE(r.s->renderer().render().ok());
    auto img = r.b->read_pixels({});
    EXPECT_TRUE(img.ok());
    EXPECT_EQ(r.b->counters().errors, 0u);
    EXPECT_EQ(r.b->counters().warnings, 0u);
    return img ? *img : image_rgba8{};
}

class showcase_on : public ::testing::TestWithParam<std::string> {};

TEST_P(showcase_on, turning_a_pass_on_or_off_changes_exactly_what_it_draws) {
    showcase_run r = open_showcase(GetParam());
    ASSERT_TRUE(r.s);
    ASSERT_NE(r.s->sky(), nullptr);
    ASSERT_NE(r.s->hud(), nullptr);
    const image_rgba8 all = frame(r, 30);
    r.s->hud()->enabled = false;
    const image_rgba8 no_hud = frame(r, 30);
    // Everything the HUD draws lies in its panel (pixels from the top-left; in memory order rows
    // count from the bottom).
    const glm::vec4 panel = r.s->hud_panel();
    ASSERT_GT(panel.z, panel.x + 100);
    std::uint32_t inside = 0, outside = 0;
    for (std::uint32_t row = 0; row < h; ++row)
        for (std::uint32_t x = 0; x < w; ++x) {
            const std::size_t p = (std::size_t(row) * w + x) * 4;
            if (std::equal(&all.pixels[p], &all.pixels[p] + 4, &no_hud.pixels[p])) continue;
            const std::uint32_t y = h - 1 - row;
            (float(x) >= panel.x && float(x) < panel.z && float(y) >= panel.y && float(y) < panel.w) ? ++inside : ++outside;
        }
    EXPECT_GT(inside, 2000u);  // the panel darkens everything behind it
    EXPECT_EQ(outside, 0u);
    // The debug pass is off until asked for; on, it outlines the visible instances' bounds.
    ASSERT_NE(r.s->debug_bounds(), nullptr);
    EXPECT_FALSE(r.s->debug_bounds()->enabled);
    r.s->debug_bounds()->enabled = true;
    const image_rgba8 debug = frame(r, 30);
    EXPECT_EQ(r.s->debug_bounds()->boxes(), r.s->renderer().stats().visible_instances);  // the same cull test
    std::size_t outlined = 0;
    for (std::size_t p = 0; p < debug.pixels.size(); p += 4)
        outlined += !std::equal(&debug.pixels[p], &debug.pixels[p] + 4, &no_hud.pixels[p]);
    EXPECT_GT(outlined, std::size_t(w * h / 20));
    r.s->debug_bounds()->enabled = false;
    // Without the sky, the pixels it drew show the world's (absent) clear: only sky pixels change,
    // and they are the ones above the ground's far edge, the top of the picture.
    r.s->sky()->enabled = false;
    r.s->world().clear_flags = clear_color_bit | clear_depth_bit;
    const image_rgba8 no_sky = frame(r, 30);
    const std::size_t top_row = std::size_t(h - 1) * w * 4, bottom_row = 0;
    EXPECT_FALSE(std::equal(&no_hud.pixels[top_row], &no_hud.pixels[top_row] + 4, &no_sky.pixels[top_row]));
    EXPECT_TRUE(std::equal(&no_hud.pixels[bottom_row], &no_hud.pixels[bottom_row] + w * 4, &no_sky.pixels[bottom_row]));
}

TEST(showcase, gl_and_vk_draw_the_same_frame) {
    showcase_run gl = open_showcase("gl"), vk = open_showcase("vk");
    ASSERT_TRUE(gl.s && vk.s);
    // The HUD shows each run's own frame time, so it is left out of the comparison.
    gl.s->hud()->enabled = vk.s->hud()->enabled = false;
    const image_rgba8 a = frame(gl, 45), b = frame(vk, 45);
    auto d = compare::diff(a, b, compare::tolerance::shaded());
    ASSERT_TRUE(d.ok()) << d.err().message;
    EXPECT_TRUE(d->within) << compare::summary(*d);
}

INSTANTIATE_TEST_SUITE_P(apis, showcase_on, ::testing::Values("gl", "vk"), [](const auto& info) { return info.param; });

}  // namespace
}  // namespace pace
