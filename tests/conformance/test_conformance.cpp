// The conformance suite: every scene on every headless backend, judged against the other
// backends, against its golden image and at its computed pixels. A failure writes the actual,
// expected, difference and mask images into the build's test output folder and names them.
#include <gtest/gtest.h>

#include <set>

#include "suite.hpp"

namespace pace::conformance {
namespace {

class conformance : public ::testing::TestWithParam<const conformance_scene*> {};

std::string list(const std::vector<std::filesystem::path>& paths) {
    std::string out;
    for (const auto& p : paths) out += "\n  " + p.string();
    return out;
}

TEST_P(conformance, backends_agree_with_each_other_the_golden_and_the_computed_pixels) {
    const conformance_scene& scene = *GetParam();
    std::vector<rendering> images;
    for (const backend_case& c : test::headless_cases()) {
        auto r = render(scene, c);
        ASSERT_TRUE(r.ok()) << r.err().message;
        for (const std::string& p : r->problems) ADD_FAILURE() << c.label() << " reported: " << p;
        for (const std::string& f : check_probes(scene, r->image)) ADD_FAILURE() << c.label() << ": " << f;
        // A scene drawn through a renderer, its instance sets and lists culled on the GPU: the
        // same image, to the bit; and with occlusion culling where the scene draws with it.
        auto same = [&](const rendering& other, const char* how) {
            for (const std::string& p : other.problems) ADD_FAILURE() << c.label() << " with " << how << " reported: " << p;
            if (other.image.pixels == r->image.pixels) return;
            const verdict v = judge_backends(scene, other.image, r->image);
            ADD_FAILURE() << c.label() << " with " << how << " against CPU culling: not equal to the bit; " << v.message
                          << list(write_failure_images(default_output_dir(), scene, other, r->image));
        };
        if (r->through_renderer) {
            auto gpu = render(scene, c, culling_mode::gpu);
            ASSERT_TRUE(gpu.ok()) << gpu.err().message;
            same(*gpu, "GPU culling");
            if (scene.instance_sets) {
                EXPECT_GT(gpu->gpu_sets, 0u) << c.label() << ": no instance set was culled on the GPU";
            }
        }
        if (scene.occlusion) {
            auto occluding = render(scene, c, culling_mode::gpu, true);
            ASSERT_TRUE(occluding.ok()) << occluding.err().message;
            same(*occluding, "GPU and occlusion culling");
            EXPECT_GT(occluding->occluded, 0u) << c.label() << ": occlusion culling hid nothing";
        }
        images.push_back(std::move(*r));
    }
    ASSERT_FALSE(images.empty());
    // Oracle 1: backend against backend (the first case is the reference).
    for (std::size_t i = 1; i < images.size(); ++i) {
        const verdict v = judge_backends(scene, images[i].image, images[0].image);
        if (!v.ok)
            ADD_FAILURE() << images[i].which.label() << " against " << images[0].which.label() << ": " << v.message
                          << list(write_failure_images(default_output_dir(), scene, images[i], images[0].image));
    }
    // Oracle 2: the golden images.
    const goldens g{default_golden_dir()};
    for (const rendering& r : images) {
        auto golden = g.load(scene, r.which.backend);
        if (!golden) {
            ADD_FAILURE() << golden.err().message;
            continue;
        }
        const verdict v = judge(scene, r.image, *golden);
        if (!v.ok)
            ADD_FAILURE() << r.which.label() << " against " << g.path_for(scene, r.which.backend).string() << ": "
                          << v.message << list(write_failure_images(default_output_dir(), scene, r, *golden));
    }
}

INSTANTIATE_TEST_SUITE_P(scenes, conformance, ::testing::ValuesIn([] {
                             std::vector<const conformance_scene*> out;
                             for (const conformance_scene& s : all_scenes()) out.push_back(&s);
                             return out;
                         }()),
                         [](const auto& info) { return info.param->name; });

TEST(conformance_table, has_at_least_sixteen_uniquely_named_scenes_with_a_drawing) {
    std::set<std::string> names;
    for (const conformance_scene& s : all_scenes()) {
        EXPECT_TRUE(names.insert(s.name).second) << "two scenes named " << s.name;
        EXPECT_TRUE(bool(s.draw)) << s.name;
        EXPECT_FALSE(s.what.empty()) << s.name;
    }
    EXPECT_GE(names.size(), 16u);
}

}  // namespace
}  // namespace pace::conformance
