// The backends time their own phases inside execute: submit and present/wait are recorded, and
// the stages of a frame add up to no more than the frame.
#include <gtest/gtest.h>

#include "pace/device/backend_registry.hpp"
#include "pace/gl/gl_backend.hpp"
#include "pace/vk/vk_backend.hpp"
#include "pace/scenes/pacemark_scene.hpp"

namespace pace {
namespace {

class profile_zones_on : public ::testing::TestWithParam<std::string> {};

TEST_P(profile_zones_on, submit_and_present_are_timed_inside_execute) {
    gl::register_gl_backend();
    vk::register_vk_backend();
    auto b = make_backend(GetParam(), {.width = 160, .height = 90, .validate = true, .gpu_timers = false});
    ASSERT_TRUE(b.ok()) << b.err().message;
    auto s = pacemark::scene::create(**b, {.instances = 8000, .width = 160, .height = 90});
    ASSERT_TRUE(s.ok());
    profiler& p = (*s)->renderer().profiler();
    p.set_tracing(true);
    // Frames in flight: from the fourth frame on, execute waits for an earlier frame's slot.
    for (std::uint64_t f = 0; f < 6; ++f) {
        (*s)->set_frame(f);
        ASSERT_TRUE((*s)->renderer().render().ok());
    }
    ASSERT_EQ(p.frames().size(), 6u);
    int submits = 0, waits = 0;
    for (const profiler::trace_event& e : p.events()) {
        submits += e.what == stage::submit;
        waits += e.what == stage::present;
    }
    EXPECT_EQ(submits, 6);  // one per frame
    EXPECT_GE(waits, 3);    // every frame that reused a slot waited (if only for zero time)
    for (const profiler::frame_times& f : p.frames()) {
        double sum = 0;
        for (stage st : {stage::cull, stage::key, stage::sort, stage::encode, stage::execute, stage::submit, stage::present})
            sum += f[std::size_t(st)];
        EXPECT_GT(f[std::size_t(stage::submit)], 0.0);
        EXPECT_LE(sum, f[std::size_t(stage::frame)] * 1.0001);
    }
    // The trace keeps execute's whole span: every submit lies inside an execute of its frame.
    auto end_of = [](const profiler::trace_event& e) {
        return e.start + std::chrono::duration_cast<profiler::clock::duration>(std::chrono::duration<double, std::milli>(e.ms));
    };
    for (const profiler::trace_event& e : p.events()) {
        if (e.what != stage::submit) continue;
        bool inside = false;
        for (const profiler::trace_event& x : p.events())
            inside |= x.what == stage::execute && x.frame == e.frame && x.start <= e.start &&
                      end_of(e) <= end_of(x) + std::chrono::microseconds(1);
        EXPECT_TRUE(inside);
    }
    EXPECT_EQ((*b)->counters().errors, 0u);
}

INSTANTIATE_TEST_SUITE_P(apis, profile_zones_on, ::testing::Values("gl", "vk"), [](const auto& info) { return info.param; });

}  // namespace
}  // namespace pace
