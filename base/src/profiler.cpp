#include "pace/base/profiler.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace pace {

void profiler::record(stage s, clock::time_point start, clock::time_point end, double nested_ms) {
    const double ms = std::chrono::duration<double, std::milli>(end - start).count();
    add(s, std::max(0.0, ms - nested_ms));
    if (tracing_) events_.push_back({s, start, ms, std::this_thread::get_id(), frames_.size()});
}

void profiler::absorb(profiler& other) {
    for (std::size_t s = 0; s < stage_count; ++s) current_[s] += other.current_[s];
    other.current_ = {};
    for (trace_event e : other.events_) {
        e.frame = frames_.size();
        if (tracing_) events_.push_back(e);
    }
    other.events_.clear();
}

void profiler::end_frame(bool keep) {
    last_ = current_;
    last_recorded_ = keep;
    if (keep) {
        frames_.push_back(current_);
        trim();
    }
    current_ = {};
}

void profiler::add_to_last(stage s, double ms) {
    last_[static_cast<std::size_t>(s)] += ms;
    if (last_recorded_ && !frames_.empty()) frames_.back()[static_cast<std::size_t>(s)] += ms;
}

std::vector<double> profiler::samples(stage s) const {
    std::vector<double> out;
    out.reserve(frames_.size());
    for (const frame_times& f : frames_) out.push_back(f[static_cast<std::size_t>(s)]);
    return out;
}

summary_stats summarize(std::vector<double> v) {
    summary_stats s;
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    s.min = v.front();
    s.max = v.back();
    s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    // Nearest-rank percentile: the smallest sample with at least 95% of samples at or below it.
    const std::size_t rank = static_cast<std::size_t>(std::ceil(0.95 * double(n)));
    s.p95 = v[std::max<std::size_t>(rank, 1) - 1];
    s.mean = std::accumulate(v.begin(), v.end(), 0.0) / double(n);
    return s;
}

std::string_view to_string(stage s) {
    switch (s) {
#define PACE_STAGE_NAME(name) \
    case stage::name: return #name;
        PACE_PROFILE_STAGES(PACE_STAGE_NAME)
#undef PACE_STAGE_NAME
        case stage::count: break;
    }
    return "unknown";
}

}  // namespace pace
