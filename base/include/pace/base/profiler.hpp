/// \file
/// The CPU profiler: scoped zones per stage, summed per frame, kept for every recorded frame so
/// medians and percentiles can be reported. With tracing on it also keeps every zone's start,
/// duration and thread, for a timeline (pacemark --trace writes them as Chrome trace events).
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <deque>
#include <string_view>
#include <thread>
#include <vector>

namespace pace {

/// The stages the profiler times, in a frame's order: X(name) each (stage, to_string and the
/// reports come from this list).
#define PACE_PROFILE_STAGES(X) \
    X(update)                  \
    X(resubmit)                \
    X(cull)                    \
    X(key)                     \
    X(sort)                    \
    X(encode)                  \
    X(execute)                 \
    X(submit)                  \
    X(present)                 \
    X(gpu)                     \
    X(frame)

/// A stage of a frame the profiler times.
enum class stage : std::uint8_t {
#define PACE_STAGE_ENUM(name) name,
    PACE_PROFILE_STAGES(PACE_STAGE_ENUM)
#undef PACE_STAGE_ENUM
    count
};
inline constexpr std::size_t stage_count = static_cast<std::size_t>(stage::count);  ///< Stages timed.
/// The stage's name, as reports print it.
std::string_view to_string(stage s);

/// Per-frame stage timings and a trace of zones, written by any thread.
class profiler {
public:
    using clock = std::chrono::steady_clock;  ///< The clock zones are timed by.
    using frame_times = std::array<double, stage_count>;  ///< milliseconds

    /// One zone of the trace: its stage, thread and span.
    struct trace_event {
        stage what{};  ///< the stage timed
        clock::time_point start{};  ///< when it started
        double ms = 0;  ///< how long it took, milliseconds
        std::thread::id thread{};  ///< the thread it ran on
        std::uint64_t frame = 0;  ///< frames ended before it, since the last reset
    };

    /// Records a span on destruction; a zone on no profiler (nullptr) records nothing, so a
    /// backend can time its phases whether or not a renderer is profiling it.
    class zone {
    public:
        /// Starts timing `s` for `p` (null: times nothing).
        zone(profiler* p, stage s) : p_(p), s_(s), start_(p ? clock::now() : clock::time_point{}) {}
        ~zone() {
            if (p_) p_->record(s_, start_, clock::now());
        }
        zone(const zone&) = delete;
        zone& operator=(const zone&) = delete;

    private:
        profiler* p_;
        stage s_;
        clock::time_point start_;
    };

    /// A zone timing `s` until it goes out of scope.
    zone scoped(stage s) { return zone(this, s); }
    /// Adds `ms` to the current frame's time of `s`.
    void add(stage s, double ms) { current_[static_cast<std::size_t>(s)] += ms; }
    /// A span of `s` that ran from start to end: summed like add, and traced when tracing.
    /// `nested_ms` is time inside the span already recorded as other stages (the backend's
    /// submit and present inside execute): the sums leave it out, so the stages of a frame add
    /// up to no more than the frame; the trace keeps the whole span, with the others nested.
    void record(stage s, clock::time_point start, clock::time_point end, double nested_ms = 0.0);
    /// Adds what `other` recorded (its current sums and its trace events) to this profiler's
    /// current frame, and clears them there: how work timed on other threads side by side joins
    /// the frame. Side by side, a frame's stage sums can add up to more than the frame.
    void absorb(profiler& other);
    /// The current frame's sum for `s` so far.
    double current(stage s) const { return current_[static_cast<std::size_t>(s)]; }

    /// Tracing keeps every span; off by default (a vector push per zone).
    void set_tracing(bool on) { tracing_ = on; }
    /// Whether zones are recorded as trace events.
    bool tracing() const { return tracing_; }
    /// The trace events recorded.
    const std::vector<trace_event>& events() const { return events_; }

    /// Ends the current frame: its sums are kept if `keep` (warm-up frames are not), then reset.
    void end_frame(bool keep = true);
    /// The times of the last frame ended.
    const frame_times& last_frame() const { return last_; }
    /// Adds to the frame just ended (e.g. GPU time, known only after the frame was submitted).
    void add_to_last(stage s, double ms);
    /// The kept frames, oldest first: at most frame_capacity() of them, the latest ones, so a
    /// long run holds a bounded window rather than every frame it ever drew.
    const std::deque<frame_times>& frames() const { return frames_; }
    /// Keeps the last `frames` frames' times (at least one).
    void set_frame_capacity(std::size_t frames) { capacity_ = std::max<std::size_t>(frames, 1); trim(); }
    /// Frames kept.
    std::size_t frame_capacity() const { return capacity_; }
    static constexpr std::size_t default_frame_capacity = 10000;  ///< Frames kept by default.
    /// Forgets every frame's times and trace events.
    void reset() {
        frames_.clear();
        events_.clear();
        current_ = {};
        last_ = {};
        last_recorded_ = false;
    }

    /// The kept frames' times of `s`, oldest first.
    std::vector<double> samples(stage s) const;

private:
    frame_times current_{};
    frame_times last_{};
    bool last_recorded_ = false;
    void trim() {
        while (frames_.size() > capacity_) frames_.pop_front();
    }
    std::deque<frame_times> frames_;
    std::size_t capacity_ = default_frame_capacity;
    bool tracing_ = false;
    std::vector<trace_event> events_;
};

/// Median, p95, minimum and maximum of a series of samples.
struct summary_stats {
    /// the statistics, in the samples' unit @{
    double median = 0, p95 = 0, min = 0, max = 0, mean = 0;
    /// @}
};
/// The median, 95th percentile, minimum, maximum and mean of `samples`.
summary_stats summarize(std::vector<double> samples);

}  // namespace pace
