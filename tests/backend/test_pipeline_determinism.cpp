// The whole frame pipeline is deterministic: the command stream's hash and the image are the same
// for 1, 2 and 4 worker threads and for the serial and threaded (render thread) pipelines, on
// every backend.
#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include "pace/backend_registry.hpp"
#include "pace/gl/gl_backend.hpp"
#include "pace/render_thread.hpp"
#include "pace/vk/vk_backend.hpp"
#include "pacemark_scene.hpp"

namespace pace {
namespace {

struct frame_result {
    std::uint64_t hash = 0;
    std::uint32_t visible = 0;
    std::vector<std::uint8_t> pixels;  // empty on null
};

frame_result render_frames(const std::string& api, bool threaded, std::uint32_t threads) {
    const backend_options bo{.width = 320, .height = 180, .validation = api != "null", .gpu_timers = false};
    auto b = threaded ? make_render_thread_backend(api, bo) : make_backend(api, bo);
    EXPECT_TRUE(b.ok()) << b.err().message;
    if (!b) return {};
    auto s = pacemark::scene::create(**b, {.instances = 60'000, .width = 320, .height = 180});
    EXPECT_TRUE(s.ok());
    (*s)->renderer().set_threads(threads);
    // Several frames, so the threaded pipeline has frames in flight when the last is read.
    for (std::uint64_t f = 30; f <= 33; ++f) {
        (*s)->set_frame(f);
        EXPECT_TRUE((*s)->renderer().render().ok());
    }
    EXPECT_TRUE((*b)->finish().ok());
    frame_result out{(*s)->renderer().last_stream().hash(), (*s)->renderer().stats().visible_instances, {}};
    if (api != "null") {
        auto img = (*b)->read_pixels({});
        EXPECT_TRUE(img.ok());
        if (img) out.pixels = std::move(img->pixels);
    }
    EXPECT_EQ((*b)->counters().errors, 0u);
    return out;
}

class pipeline_determinism : public ::testing::TestWithParam<std::string> {};

TEST_P(pipeline_determinism, same_stream_and_image_for_any_threads_serial_or_threaded) {
    gl::register_gl_backend();
    vk::register_vk_backend();
    const tbb::global_control allow_four(tbb::global_control::max_allowed_parallelism, 4);
    const frame_result reference = render_frames(GetParam(), false, 1);
    EXPECT_GT(reference.visible, 5000u);
    for (bool threaded : {false, true})
        for (std::uint32_t threads : {1u, 2u, 4u}) {
            if (!threaded && threads == 1) continue;
            SCOPED_TRACE((threaded ? "threaded, " : "serial, ") + std::to_string(threads) + " threads");
            const frame_result r = render_frames(GetParam(), threaded, threads);
            EXPECT_EQ(r.hash, reference.hash);
            EXPECT_EQ(r.visible, reference.visible);
            EXPECT_TRUE(r.pixels == reference.pixels);
        }
}

INSTANTIATE_TEST_SUITE_P(backends, pipeline_determinism, ::testing::Values("null", "gl", "vk"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace pace
