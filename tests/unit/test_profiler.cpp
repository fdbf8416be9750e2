#include <gtest/gtest.h>

#include <thread>

#include "pace/base/profiler.hpp"

namespace pace {
namespace {

TEST(profiler, summary_gives_median_p95_min_max) {
    std::vector<double> v;
    for (int i = 1; i <= 100; ++i) v.push_back(double(101 - i));
    const summary_stats s = summarize(v);
    EXPECT_DOUBLE_EQ(s.median, 50.5);
    EXPECT_DOUBLE_EQ(s.p95, 95.0);
    EXPECT_DOUBLE_EQ(s.min, 1.0);
    EXPECT_DOUBLE_EQ(s.max, 100.0);
    EXPECT_DOUBLE_EQ(summarize({3.0, 1.0, 2.0}).median, 2.0);
    EXPECT_DOUBLE_EQ(summarize({}).median, 0.0);
}

TEST(profiler, zones_sum_per_stage_within_a_frame) {
    profiler p;
    p.add(stage::sort, 1.5);
    p.add(stage::sort, 2.0);
    { auto z = p.scoped(stage::cull); std::this_thread::sleep_for(std::chrono::milliseconds(2)); }
    p.end_frame();
    ASSERT_EQ(p.frames().size(), 1u);
    EXPECT_DOUBLE_EQ(p.frames()[0][static_cast<std::size_t>(stage::sort)], 3.5);
    EXPECT_GE(p.frames()[0][static_cast<std::size_t>(stage::cull)], 2.0);
    p.add(stage::sort, 9.0);
    p.end_frame(false);  // not recorded (warm-up)
    EXPECT_EQ(p.frames().size(), 1u);
    EXPECT_DOUBLE_EQ(p.last_frame()[static_cast<std::size_t>(stage::sort)], 9.0);
    EXPECT_EQ(p.samples(stage::sort), (std::vector<double>{3.5}));
}

TEST(profiler, tracing_keeps_each_span_with_its_thread_and_frame) {
    profiler p;
    { auto z = p.scoped(stage::cull); }
    EXPECT_TRUE(p.events().empty());  // off by default
    p.set_tracing(true);
    const auto t0 = profiler::clock::now();
    p.record(stage::sort, t0, t0 + std::chrono::microseconds(1500));
    p.end_frame();
    std::thread([&] { p.record(stage::encode, t0, t0 + std::chrono::milliseconds(2)); }).join();
    ASSERT_EQ(p.events().size(), 2u);
    EXPECT_EQ(p.events()[0].what, stage::sort);
    EXPECT_DOUBLE_EQ(p.events()[0].ms, 1.5);
    EXPECT_EQ(p.events()[0].frame, 0u);
    EXPECT_EQ(p.events()[0].thread, std::this_thread::get_id());
    EXPECT_EQ(p.events()[1].frame, 1u);
    EXPECT_NE(p.events()[1].thread, std::this_thread::get_id());
    EXPECT_DOUBLE_EQ(p.frames()[0][static_cast<std::size_t>(stage::sort)], 1.5);
    p.reset();
    EXPECT_TRUE(p.events().empty());
}

TEST(profiler, a_span_leaves_out_the_stages_nested_in_it_but_traces_whole) {
    profiler p;
    p.set_tracing(true);
    const auto t0 = profiler::clock::now();
    p.record(stage::submit, t0 + std::chrono::milliseconds(1), t0 + std::chrono::milliseconds(2));
    p.record(stage::present, t0 + std::chrono::milliseconds(2), t0 + std::chrono::milliseconds(5));
    p.record(stage::execute, t0, t0 + std::chrono::milliseconds(6), p.current(stage::submit) + p.current(stage::present));
    p.end_frame();
    const auto& f = p.frames()[0];
    EXPECT_DOUBLE_EQ(f[static_cast<std::size_t>(stage::execute)], 2.0);
    EXPECT_DOUBLE_EQ(f[static_cast<std::size_t>(stage::submit)], 1.0);
    EXPECT_DOUBLE_EQ(f[static_cast<std::size_t>(stage::present)], 3.0);
    ASSERT_EQ(p.events().size(), 3u);
    EXPECT_DOUBLE_EQ(p.events()[2].ms, 6.0);  // the trace keeps execute's whole span
    // Nested time beyond the span never makes a stage negative.
    p.record(stage::execute, t0, t0 + std::chrono::milliseconds(1), 5.0);
    EXPECT_DOUBLE_EQ(p.current(stage::execute), 0.0);
}

TEST(profiler, keeps_a_bounded_window_of_the_latest_frames) {
    profiler p;
    EXPECT_EQ(p.frame_capacity(), profiler::default_frame_capacity);
    p.set_frame_capacity(3);
    for (int f = 0; f < 10; ++f) {
        p.add(stage::sort, double(f));
        p.end_frame();
    }
    ASSERT_EQ(p.frames().size(), 3u);
    EXPECT_EQ(p.samples(stage::sort), (std::vector<double>{7, 8, 9}));
    p.add_to_last(stage::sort, 0.5);
    EXPECT_DOUBLE_EQ(p.frames().back()[static_cast<std::size_t>(stage::sort)], 9.5);
}

}  // namespace
}  // namespace pace
