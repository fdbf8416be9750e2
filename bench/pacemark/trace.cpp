#include "trace.hpp"

#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

namespace pace::pacemark {

status write_trace(const measurement& m, const std::string& backend_name, const std::string& path) {
    using nlohmann::json;
    json events = json::array();
    auto us_since_epoch = [&](profiler::clock::time_point t) {
        return std::chrono::duration<double, std::micro>(t - m.epoch).count();
    };
    std::map<std::thread::id, int> tids;
    std::map<std::uint64_t, double> execute_start_us;  // per frame, for placing GPU passes
    for (const profiler::trace_event& e : m.events) {
        const auto [it, added] = tids.emplace(e.thread, int(tids.size()) + 1);
        const double ts = us_since_epoch(e.start);
        events.push_back({{"name", std::string(to_string(e.what))}, {"cat", "cpu"}, {"ph", "X"}, {"ts", ts},
                          {"dur", e.ms * 1000.0}, {"pid", 1}, {"tid", it->second}, {"args", {{"frame", e.frame}}}});
        if (e.what == stage::execute && !execute_start_us.count(e.frame)) execute_start_us[e.frame] = ts;
    }
    for (const auto& [id, tid] : tids)
        events.push_back({{"name", "thread_name"}, {"ph", "M"}, {"pid", 1}, {"tid", tid},
                          {"args", {{"name", id == m.main_thread ? "main thread" : "render thread"}}}});
    // GPU timestamps come back a few frames late and on the device's clock: each pass is drawn
    // with its measured duration, starting where the frame that received it began executing.
    constexpr int gpu_tid = 1000;
    events.push_back({{"name", "thread_name"}, {"ph", "M"}, {"pid", 1}, {"tid", gpu_tid}, {"args", {{"name", "GPU (" + backend_name + ")"}}}});
    for (const gpu_frame& g : m.gpu) {
        auto at = execute_start_us.find(g.frame);
        if (at == execute_start_us.end()) continue;
        double ts = at->second;
        for (const gpu_pass_time& p : g.passes) {
            events.push_back({{"name", p.pass}, {"cat", "gpu"}, {"ph", "X"}, {"ts", ts}, {"dur", p.ms * 1000.0}, {"pid", 1},
                              {"tid", gpu_tid}, {"args", {{"reported_after_frame", g.frame}, {"ms", p.ms}}}});
            ts += p.ms * 1000.0;
        }
    }
    std::ofstream f(path);
    f << json{{"traceEvents", events}, {"displayTimeUnit", "ms"}}.dump() << '\n';
    f.close();  // flushes: a full disk fails here, not silently later
    if (!f) return make_error(log_code::io_error, "--trace: cannot write " + path);
    return {};
}

}  // namespace pace::pacemark
