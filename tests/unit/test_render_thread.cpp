// The render thread: the inner backend lives on one thread, frames are handed over without
// waiting (up to the bound), calls keep their order, and errors of executed frames come back
// (label parallel; runs under TSan).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <set>
#include <thread>

#include "pace/device/backend_registry.hpp"
#include "pace/device/null_backend.hpp"
#include "pace/device/render_thread.hpp"

namespace pace {
namespace {

// A null backend whose execute waits at a gate the test opens, and which records the threads
// it was called on and the hashes of the streams it executed, in order.
class gated_backend final : public backend {
public:
    struct shared {
        std::mutex mutex;
        std::condition_variable opened;
        bool open = true;
        std::set<std::thread::id> threads;
        std::vector<std::uint64_t> executed;
        std::atomic<int> waiting{0};
    };
    explicit gated_backend(shared& s) : s_(s), inner_(make_null_backend()) {}

    std::string_view name() const override { return "gated"; }
    device_info device() const override { return {"gate", "1"}; }
    std::uint32_t frame_latency() const override { return inner_->frame_latency(); }
#define PACE_SEEN_CALL(ret, fn, params, args, qual) \
    ret fn params qual override { return seen(), inner_->fn args; }
    PACE_BACKEND_CALLS(PACE_SEEN_CALL)
#undef PACE_SEEN_CALL
    status execute(const command_stream& stream) override {
        seen();
        std::unique_lock lock(s_.mutex);
        ++s_.waiting;
        s_.opened.wait(lock, [&] { return s_.open; });
        --s_.waiting;
        s_.executed.push_back(stream.hash());
        return inner_->execute(stream);
    }
    status execute_part(const command_stream& part) override {
        seen();
        std::lock_guard lock(s_.mutex);
        s_.executed.push_back(part.hash());
        return inner_->execute_part(part);
    }
    status finish() override { return seen(), inner_->finish(); }
    std::vector<gpu_pass_time> gpu_times() override { return seen(), inner_->gpu_times(); }

private:
    void seen() const {
        std::lock_guard lock(s_.mutex);
        s_.threads.insert(std::this_thread::get_id());
    }
    shared& s_;
    std::unique_ptr<backend> inner_;
};

command_stream frame_stream(std::uint32_t n) {
    command_stream s;
    s.begin_pass({});
    s.set_viewport({.x = 0, .y = 0, .width = std::int32_t(n + 1), .height = 1});
    s.end_pass({});
    return s;
}

result<std::unique_ptr<backend>> gated(gated_backend::shared& s) {
    return render_thread_backend::create([&s]() -> result<std::unique_ptr<backend>> {
        return std::unique_ptr<backend>(std::make_unique<gated_backend>(s));
    });
}

TEST(render_thread, hands_frames_over_without_waiting_up_to_the_bound) {
    gated_backend::shared s;
    auto rt = gated(s);
    ASSERT_TRUE(rt.ok());
    EXPECT_EQ(static_cast<render_thread_backend&>(**rt).frames_in_flight(), 2u);
    {
        std::lock_guard lock(s.mutex);
        s.open = false;
    }
    // Two frames go over while the device is stuck on the first.
    ASSERT_TRUE((*rt)->execute(frame_stream(0)).ok());
    ASSERT_TRUE((*rt)->execute(frame_stream(1)).ok());
    // A third must wait for a free stream.
    std::atomic<bool> third_returned{false};
    std::thread app([&] {
        EXPECT_TRUE((*rt)->execute(frame_stream(2)).ok());
        third_returned = true;
    });
    while (s.waiting.load() == 0) std::this_thread::yield();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_FALSE(third_returned.load());
    {
        std::lock_guard lock(s.mutex);
        s.open = true;
    }
    s.opened.notify_all();
    app.join();
    EXPECT_TRUE(third_returned.load());
    ASSERT_TRUE((*rt)->finish().ok());
    // In order, each its own stream.
    EXPECT_EQ(s.executed, (std::vector<std::uint64_t>{frame_stream(0).hash(), frame_stream(1).hash(), frame_stream(2).hash()}));
    EXPECT_EQ((*rt)->counters().frames, 3u);
    rt->reset();
    // Every call reached the inner backend on one thread, not the test's.
    ASSERT_EQ(s.threads.size(), 1u);
    EXPECT_NE(*s.threads.begin(), std::this_thread::get_id());
}

TEST(render_thread, a_frame_stays_in_use_for_the_frames_it_may_wait_behind) {
    gated_backend::shared shared;
    auto rt = render_thread_backend::create([&]() -> result<std::unique_ptr<backend>> {
        return std::unique_ptr<backend>(new gated_backend(shared));
    }, 3);
    ASSERT_TRUE(rt.ok());
    EXPECT_EQ((*rt)->frame_latency(), 0u + 3u);  // the null backend's none, plus three frames handed over
}

TEST(render_thread, calls_after_frames_see_them_executed) {
    auto rt = make_render_thread_backend("null", {});
    ASSERT_TRUE(rt.ok()) << rt.err().message;
    for (std::uint32_t i = 0; i < 5; ++i) ASSERT_TRUE((*rt)->execute(frame_stream(i)).ok());
    // No finish: the counters call is carried out after the five frames handed over before it.
    EXPECT_EQ((*rt)->counters().frames, 5u);
    EXPECT_EQ((*rt)->name(), "null");
}

TEST(render_thread, an_error_in_a_frame_comes_back_from_a_later_call) {
    auto rt = make_render_thread_backend("null", {.validate = true});
    ASSERT_TRUE(rt.ok());
    auto buf = (*rt)->create_buffer({.name = "gone", .kind = buffer_kind::vertex, .size = 64});
    ASSERT_TRUE(buf.ok());
    ASSERT_TRUE((*rt)->destroy(*buf).ok());
    command_stream bad;
    bad.begin_pass({});
    bad.bind_vertex_buffer({.stream = 0, .buffer = *buf, .offset = 0});
    bad.end_pass({});
    const status handed = (*rt)->execute(bad);  // may or may not have run yet
    const status later = (*rt)->finish();
    const status& failed = handed.ok() ? later : handed;
    ASSERT_FALSE(failed.ok());
    EXPECT_EQ(failed.err().code, log_code::stale_handle) << failed.err().message;
    // Reported once: the next frame starts clean.
    EXPECT_TRUE((*rt)->execute(frame_stream(0)).ok());
    EXPECT_TRUE((*rt)->finish().ok());
}

TEST(render_thread, traces_its_own_timeline_on_its_own_thread) {
    auto made = make_render_thread_backend("null", {});
    ASSERT_TRUE(made.ok());
    auto& rt = static_cast<render_thread_backend&>(**made);
    ASSERT_TRUE(rt.execute(frame_stream(0)).ok());  // before tracing: not kept
    rt.set_tracing(true);
    for (std::uint32_t i = 0; i < 3; ++i) {
        ASSERT_TRUE(rt.execute_part(frame_stream(i)).ok());
        ASSERT_TRUE(rt.execute(frame_stream(i)).ok());
    }
    ASSERT_TRUE(rt.finish().ok());
    const std::vector<profiler::trace_event> events = rt.trace_events();
    ASSERT_EQ(events.size(), 6u);  // one execute per piece handed over
    for (std::size_t i = 0; i < events.size(); ++i) {
        EXPECT_EQ(events[i].what, stage::execute);
        EXPECT_EQ(events[i].frame, i / 2);  // two pieces a frame
        EXPECT_NE(events[i].thread, std::this_thread::get_id());
    }
}

TEST(render_thread, a_backend_that_cannot_be_made_is_an_error_not_a_thread) {
    auto rt = make_render_thread_backend("no-such-backend", {});
    ASSERT_FALSE(rt.ok());
    EXPECT_EQ(rt.err().code, log_code::unknown_backend);
    // A backend whose options tie it to the thread that made it (a window) is refused; the same
    // backend with other options runs on the render thread.
    register_backend({"test-windowed", "a null backend that is a window with context 'window'",
                      [](const backend_options&) { return make_null_backend({}); }, {},
                      [](const backend_options& o) { return o.context == "window"; }});
    auto window = make_render_thread_backend("test-windowed", {.context = "window"});
    ASSERT_FALSE(window.ok());
    EXPECT_NE(window.err().message.find("test-windowed with context 'window' must be driven from the thread that made it"),
              std::string::npos)
        << window.err().message;
    auto offscreen = make_render_thread_backend("test-windowed", {});
    ASSERT_TRUE(offscreen.ok()) << offscreen.err().message;
    EXPECT_TRUE((*offscreen)->finish().ok());
}

}  // namespace
}  // namespace pace
