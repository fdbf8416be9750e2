// A frame captured on one backend and replayed on every headless case draws the image the
// capturing backend drew: to the bit for the Pacemark frame, within the shaded tolerance for the
// showcase (lighting, blending and the shadow map's filtering). Every replay runs through the
// validating layer and the API's own validation without a message.
#include <gtest/gtest.h>

#include "pace/backend_registry.hpp"
#include "pace/capture/capturing_backend.hpp"
#include "pace/capture/replay.hpp"
#include "pace/compare/image_diff.hpp"
#include "pace/scenes/pacemark_scene.hpp"
#include "../support/backend_cases.hpp"

namespace pace {
namespace {

constexpr std::uint32_t w = 160, h = 90;

struct captured {
    capture::frame_capture frame;
    image_rgba8 image;
};

captured capture_on(const test::backend_case& at, bool showcase) {
    test::register_backends();
    auto made = make_backend(at.backend, {.width = w, .height = h, .context = at.context, .validation = true,
                                          .validate = true, .gpu_timers = false});
    EXPECT_TRUE(made.ok()) << made.err().message;
    if (!made) return {};
    constexpr std::uint64_t frame = 4;
    auto layer = std::make_unique<capture::capturing_backend>(std::move(*made), frame, w, h);
    capture::capturing_backend& c = *layer;
    std::unique_ptr<backend> b = std::move(layer);
    auto s = pacemark::scene::create(*b, {.instances = showcase ? 300u : 2000u, .width = w, .height = h, .showcase = showcase});
    EXPECT_TRUE(s.ok()) << s.err().message;
    if (!s) return {};
    for (std::uint64_t f = 0; f <= frame; ++f) {
        (*s)->set_frame(f);
        EXPECT_TRUE((*s)->renderer().render().ok());
    }
    EXPECT_TRUE(c.captured());
    auto img = b->read_pixels({});
    EXPECT_TRUE(img.ok());
    EXPECT_EQ(b->counters().errors, 0u);
    return {c.capture(), img ? *img : image_rgba8{}};
}

image_rgba8 replay_on(const test::backend_case& at, const capture::frame_capture& c) {
    auto b = make_backend(at.backend, {.width = c.width, .height = c.height, .context = at.context, .validation = true,
                                       .validate = true, .gpu_timers = false});
    EXPECT_TRUE(b.ok()) << b.err().message;
    if (!b) return {};
    image_rgba8 img;
    {
        auto r = capture::replayer::create(**b, c);
        EXPECT_TRUE(r.ok()) << r.err().message;
        if (!r) return {};
        for (int i = 0; i < 2; ++i) EXPECT_TRUE((*r)->frame().ok());
        auto pixels = (*b)->read_pixels({});
        EXPECT_TRUE(pixels.ok());
        if (pixels) img = *pixels;
    }
    EXPECT_EQ((*b)->counters().errors, 0u) << at.label();
    EXPECT_EQ((*b)->counters().warnings, 0u) << at.label();
    return img;
}

void expect_same(const image_rgba8& replayed, const image_rgba8& captured, const compare::tolerance& t, const std::string& what) {
    auto d = compare::diff(replayed, captured, t);
    ASSERT_TRUE(d.ok()) << what << ": " << d.err().message;
    EXPECT_TRUE(d->within) << what << ": " << compare::summary(*d);
}

TEST(capture_replay, the_pacemark_frame_captured_on_gl_replays_to_the_bit_everywhere) {
    const captured c = capture_on({"gl", "osmesa"}, false);
    ASSERT_FALSE(c.frame.resources.empty());
    for (const test::backend_case& at : test::headless_cases())
        expect_same(replay_on(at, c.frame), c.image, compare::tolerance::exact(), "gl_osmesa -> " + at.label());
}

TEST(capture_replay, the_showcase_captured_on_vk_replays_on_every_case) {
    const captured c = capture_on({"vk", ""}, true);
    ASSERT_FALSE(c.frame.resources.empty());
    for (const test::backend_case& at : test::headless_cases()) {
        const image_rgba8 img = replay_on(at, c.frame);
        // On its own backend the replay is the frame itself.
        expect_same(img, c.image, at.backend == "vk" ? compare::tolerance::exact() : compare::tolerance::shaded(),
                    "vk -> " + at.label());
    }
}

}  // namespace
}  // namespace pace
