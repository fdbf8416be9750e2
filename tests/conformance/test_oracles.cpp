// Negative controls: each oracle must be able to fail. Each is shown a 1-pixel shift, one changed
// pixel, swapped colour channels and an image of the wrong size, on the committed golden images
// of real scenes (the comparator's own controls are in tests/unit/test_image_diff.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "../support/image_mutations.hpp"
#include "suite.hpp"

namespace pace::conformance {
namespace {

using test::channels_swapped;
using test::cropped;
using test::one_pixel_changed;
using test::shifted_right;

// The oracles on real scenes, against their committed goldens.
class oracle_controls : public ::testing::TestWithParam<std::string> {
protected:
    const conformance_scene& scene() { return *find_scene(GetParam()); }
    image_rgba8 golden() {
        auto g = goldens{default_golden_dir()}.load(scene(), "gl");
        EXPECT_TRUE(g.ok()) << g.err().message;
        return g.ok() ? *g : image_rgba8{};
    }
};

TEST_P(oracle_controls, the_image_oracles_accept_the_golden_itself) {
    EXPECT_TRUE(judge(scene(), golden(), golden()).ok);
}

TEST_P(oracle_controls, the_image_oracles_reject_a_one_pixel_shift) {
    const verdict v = judge(scene(), shifted_right(golden()), golden());
    EXPECT_FALSE(v.ok) << v.message;
}

TEST_P(oracle_controls, the_image_oracles_reject_swapped_channels) {
    const verdict v = judge(scene(), channels_swapped(golden()), golden());
    EXPECT_FALSE(v.ok) << v.message;
}

TEST_P(oracle_controls, the_image_oracles_reject_the_wrong_size) {
    const verdict v = judge(scene(), cropped(golden()), golden());
    EXPECT_FALSE(v.ok);
    EXPECT_NE(v.message.find("sizes differ"), std::string::npos) << v.message;
}

TEST_P(oracle_controls, the_computed_pixels_reject_swapped_channels_and_a_changed_probe) {
    ASSERT_FALSE(scene().probes.empty());
    EXPECT_TRUE(check_probes(scene(), golden()).empty());
    EXPECT_FALSE(check_probes(scene(), channels_swapped(golden())).empty());
    const probe& p = scene().probes.front();
    EXPECT_FALSE(check_probes(scene(), one_pixel_changed(golden(), p.x, p.y)).empty());
}

INSTANTIATE_TEST_SUITE_P(scenes, oracle_controls,
                         ::testing::Values("texture_nearest", "texture_linear", "pacemark_frame0", "obj_lambert"),
                         [](const auto& info) { return info.param; });

TEST(oracle_controls_exact, flat_scenes_reject_one_changed_pixel) {
    for (const char* name : {"texture_nearest", "pacemark_frame0", "materials_128"}) {
        const conformance_scene& scene = *find_scene(name);
        ASSERT_EQ(scene.kind, scene_kind::flat) << name;
        auto g = goldens{default_golden_dir()}.load(scene, "gl");
        ASSERT_TRUE(g.ok()) << g.err().message;
        EXPECT_FALSE(judge(scene, one_pixel_changed(*g, g->width / 3, g->height / 3), *g).ok) << name;
    }
}

TEST(oracle_controls_edge, the_edge_rule_excuses_the_documented_tie_and_nothing_more) {
    const conformance_scene& scene = *find_scene("debug_bounds");
    ASSERT_FALSE(scene.edge_rule.empty());
    const goldens g{default_golden_dir()};
    auto gl = g.load(scene, "gl"), vk = g.load(scene, "vk");
    ASSERT_TRUE(gl.ok() && vk.ok());
    const verdict backends = judge_backends(scene, *vk, *gl);
    ASSERT_TRUE(backends.ok) << backends.message;
    EXPECT_EQ(backends.stats->excused, 4u);  // the box's four corners (line ends), and they alone
    EXPECT_EQ(backends.stats->differing, 4u);
    // Without the rule the same images differ; with it, a shifted or recoloured picture still fails.
    conformance_scene strict = scene;
    strict.edge_rule.clear();
    EXPECT_FALSE(judge_backends(strict, *vk, *gl).ok);
    EXPECT_FALSE(judge(scene, shifted_right(*gl), *gl).ok);
    EXPECT_FALSE(judge(scene, channels_swapped(*gl), *gl).ok);
    EXPECT_FALSE(judge(scene, one_pixel_changed(*gl, 128, 128), *gl).ok);
}

TEST(golden_oracle, a_missing_golden_fails_and_says_how_to_make_one) {
    const goldens g{std::filesystem::temp_directory_path() / "pace-no-goldens-here"};
    auto img = g.load(*find_scene("clear"), "gl");
    ASSERT_FALSE(img.ok());
    EXPECT_NE(img.err().message.find("no golden image"), std::string::npos);
    EXPECT_NE(img.err().message.find("--update-goldens"), std::string::npos);
}

}  // namespace
}  // namespace pace::conformance
