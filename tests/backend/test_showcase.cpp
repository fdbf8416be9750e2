// The showcase frame (shadow map, sky box, world, post, HUD) draws the same on gl and vk, and
// turning a pass off changes exactly what that pass drew.
#include <gtest/gtest.h>

#include "pace/device/backend_registry.hpp"
#include "pace/compare/image_diff.hpp"
#include "pace/gl/gl_backend.hpp"
#include "pace/vk/vk_backend.hpp"
#include <GLFW/glfw3.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "pace/base/resident_memory.hpp"
#include "pace/scenes/pacemark_scene.hpp"
#include "pace/scenes/showcase_controls.hpp"

namespace pace {
namespace {

constexpr std::uint32_t w = 320, h = 180;

struct showcase_run {
    std::unique_ptr<backend> b;
    std::unique_ptr<pacemark::scene> s;
};

showcase_run open_showcase(const std::string& api, std::uint32_t width = w, std::uint32_t height = h) {
    gl::register_gl_backend();
    vk::register_vk_backend();
    auto b = make_backend(api, {.width = width, .height = height, .validation = true, .validate = true, .gpu_timers = false});
    EXPECT_TRUE(b.ok()) << b.err().message;
    if (!b) return {};
    auto s = pacemark::scene::create(**b, {.instances = 2000, .width = width, .height = height, .showcase = true});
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

// A resize rebuilds the default target and the post pass's source (a target of scale 1, which
// the post pass samples through its parameter block): the frame then equals the one a backend
// made at the new size draws. The HUD is off: its figures are timings.
TEST_P(showcase_on, after_a_resize_the_frame_equals_one_made_at_that_size) {
    showcase_run r = open_showcase(GetParam());
    ASSERT_TRUE(r.s);
    r.s->hud()->enabled = false;
    (void)frame(r, 30);
    ASSERT_TRUE(r.s->resize(200, 150).ok());
    EXPECT_EQ(r.b->default_target_size(), (extent2d{200, 150}));
    EXPECT_EQ(r.s->renderer().size(), (extent2d{200, 150}));
    const image_rgba8 resized = frame(r, 30);
    ASSERT_EQ(resized.width, 200u);
    ASSERT_EQ(resized.height, 150u);

    showcase_run fresh = open_showcase(GetParam(), 200, 150);
    ASSERT_TRUE(fresh.s);
    fresh.s->hud()->enabled = false;
    const image_rgba8 expected = frame(fresh, 30);
    EXPECT_EQ(resized.pixels, expected.pixels);
    EXPECT_FALSE(r.s->resize(0, 150).ok());
}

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
    EXPECT_EQ(r.s->debug_bounds()->boxes(), r.s->world().stats().visible_transforms);  // the same cull test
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
    r.s->sky()->enabled = true;
    r.s->world().clear_flags = 0;
    // Without the shadow map, the shadows on the ground and the crowd light up; the sky above
    // the ground's far edge (the top rows) has none to lose.
    pacemark::showcase& sc = *r.s->get_showcase();
    ASSERT_NE(sc.shadow_map(), nullptr);
    sc.shadow_map()->enabled = false;
    const image_rgba8 no_shadow = frame(r, 30);
    std::size_t lit = 0, brighter = 0;
    for (std::size_t p = 0; p < no_shadow.pixels.size(); p += 4) {
        if (std::equal(&no_shadow.pixels[p], &no_shadow.pixels[p] + 4, &no_hud.pixels[p])) continue;
        ++lit;
        brighter += no_shadow.pixels[p] + no_shadow.pixels[p + 1] + no_shadow.pixels[p + 2] >
                    no_hud.pixels[p] + no_hud.pixels[p + 1] + no_hud.pixels[p + 2];
    }
    EXPECT_GT(lit, std::size_t(w * h / 50));
    EXPECT_EQ(brighter, lit);  // a shadow only ever darkens
    EXPECT_TRUE(std::equal(&no_hud.pixels[top_row], &no_hud.pixels[top_row] + w * 4, &no_shadow.pixels[top_row]));
    sc.shadow_map()->enabled = true;
    // Without the post pass, the frame is the world's target as it is.
    ASSERT_NE(sc.post(), nullptr);
    sc.post()->enabled = false;
    const image_rgba8 no_post = frame(r, 30);
    auto scene_target = r.b->read_pixels(sc.world().target);
    ASSERT_TRUE(scene_target.ok()) << scene_target.err().message;
    EXPECT_TRUE(sc.world().target.valid());
    EXPECT_EQ(no_post.pixels, scene_target->pixels);
    EXPECT_NE(no_post.pixels, no_hud.pixels);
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

std::vector<std::string> pass_names(pacemark::scene& s) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < s.renderer().pass_count(); ++i) out.push_back(s.renderer().pass(i)->name());
    return out;
}

TEST(showcase, a_configuration_applied_while_running_replaces_the_passes_and_a_bad_one_changes_nothing) {
    showcase_run r = open_showcase("gl");
    ASSERT_TRUE(r.s);
    r.s->hud()->enabled = false;
    const std::vector<std::string> before = pass_names(*r.s);
    const image_rgba8 first = frame(r, 10);
    pacemark::showcase& sc = *r.s->get_showcase();
    // Parses, but cannot be built: no world pass. The running configuration stays, and draws the same.
    auto no_world = config::parse_renderer_config(R"({ "passes": [ { "type": "sky_box" } ] })");
    ASSERT_TRUE(no_world.ok());
    status st = sc.apply(*no_world);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.err().message.find("needs a world pass"), std::string::npos) << st.err().message;
    EXPECT_EQ(pass_names(*r.s), before);
    EXPECT_EQ(frame(r, 10).pixels, first.pixels);
    // A target the post pass reads but that the world does not draw: built, applied, drawn.
    auto simple = config::parse_renderer_config(R"({ "passes": [ { "type": "sky_box" }, { "type": "world", "clear": [] } ] })");
    ASSERT_TRUE(simple.ok());
    ASSERT_TRUE(sc.apply(*simple).ok());
    EXPECT_EQ(pass_names(*r.s), (std::vector<std::string>{"sky_box", "world"}));
    EXPECT_EQ(sc.shadow_map(), nullptr);
    const image_rgba8 unshadowed = frame(r, 10);
    EXPECT_NE(unshadowed.pixels, first.pixels);
    // And back to the default, which draws what it drew before.
    ASSERT_TRUE(sc.apply(pacemark::showcase_config()).ok());
    sc.hud()->enabled = false;
    EXPECT_EQ(pass_names(*r.s), before);
    EXPECT_EQ(frame(r, 10).pixels, first.pixels);
}

TEST(showcase, controls_reload_a_changed_file_and_keep_running_on_a_bad_one) {
    showcase_run r = open_showcase("gl");
    ASSERT_TRUE(r.s);
    const std::filesystem::path path = std::filesystem::temp_directory_path() / "pace-showcase-reload.json";
    auto write = [&](const std::string& text, int seconds) {
        std::ofstream(path) << text;
        // A later modification time than the last one seen, whatever the file system's resolution.
        std::filesystem::last_write_time(path, std::filesystem::file_time_type::clock::now() + std::chrono::seconds(seconds));
    };
    write(R"({ "passes": [ { "type": "world" } ] })", 0);
    pacemark::showcase_controls controls(*r.s->get_showcase(), path.string());
    ASSERT_TRUE(controls.reload().ok());
    EXPECT_EQ(pass_names(*r.s), (std::vector<std::string>{"world"}));
    write(R"({ "passes": [ { "type": "world" }, { "type": "bloom" } ] })", 5);
    EXPECT_TRUE(controls.step());  // sees the change, fails to load it: the world alone stays
    EXPECT_EQ(pass_names(*r.s), (std::vector<std::string>{"world"}));
    write(R"({ "passes": [ { "type": "sky_box" }, { "type": "world", "clear": ["depth"] }, { "type": "hud" } ] })", 10);
    EXPECT_TRUE(controls.step());
    EXPECT_EQ(pass_names(*r.s), (std::vector<std::string>{"sky_box", "world", "hud"}));
    frame(r, 3);
    std::filesystem::remove(path);
    // The keys' passes.
    EXPECT_EQ(pacemark::showcase_controls::pass_for_key(GLFW_KEY_1), "shadow_map");
    EXPECT_EQ(pacemark::showcase_controls::pass_for_key(GLFW_KEY_6), "hud");
    EXPECT_EQ(pacemark::showcase_controls::pass_for_key(GLFW_KEY_7), "");
    EXPECT_TRUE(r.s->get_showcase()->toggle("hud"));
    EXPECT_FALSE(r.s->get_showcase()->hud()->enabled);
    EXPECT_FALSE(r.s->get_showcase()->toggle("bloom"));
}

// Resident memory stays flat over frames once warm. On vk it did not: the shadowed program's
// PCF loop was bounded by a material constant, and lavapipe compiled and kept a variant of the
// fragment shader with the value inlined on every bind of a material's block, about 10 MiB a
// frame here. (Not run under ASan, whose quarantine holds freed memory resident.)
TEST_P(showcase_on, resident_memory_stays_flat_once_warm) {
    showcase_run r = open_showcase(GetParam());
    ASSERT_TRUE(r.s);
    for (std::uint64_t f = 0; f < 10; ++f) (void)frame(r, f);
    const std::uint64_t warm = resident_memory_kib();
    ASSERT_GT(warm, 0u) << "no VmRSS in /proc/self/status";
    for (std::uint64_t f = 10; f < 40; ++f) (void)frame(r, f);
    const std::uint64_t end = resident_memory_kib();
    EXPECT_LT(end, warm + 24 * 1024) << "resident memory grew from " << warm / 1024 << " MiB to " << end / 1024
                                     << " MiB over 30 frames";
}

INSTANTIATE_TEST_SUITE_P(apis, showcase_on, ::testing::Values("gl", "vk"), [](const auto& info) { return info.param; });

}  // namespace
}  // namespace pace
