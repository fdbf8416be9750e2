// One pacemark measurement: a backend and the scene on it, rendered for warm-up plus measured
// frames, summarised as a run_result. The single run, the sweeps and the trace share it.
#pragma once

#include <functional>
#include <thread>
#include <memory>
#include <vector>

#include "options.hpp"
#include "pace/scenes/crowd_controls.hpp"
#include "pace/scenes/showcase_controls.hpp"
#include "pace/device/backend.hpp"
#include "pace/capture/capturing_backend.hpp"
#include "pace/scenes/pacemark_scene.hpp"
#include "report.hpp"

namespace pace::pacemark {

struct session {
    std::unique_ptr<backend> b;
    std::unique_ptr<scene> s;
    std::unique_ptr<showcase_controls> controls;  // the showcase's reloads and window keys
    std::unique_ptr<crowd_controls> crowd_keys;   // the crowd scene's window keys
    capture::capturing_backend* capture = nullptr;  // with --capture: the layer around b
};

// The backend pace renders with: make_backend, on a render thread with --pipeline threaded.
result<std::unique_ptr<backend>> make_pace_backend(const options& o, std::string_view name, const backend_options& bo);

// --sort as the renderer's enum.
sort_algorithm sort_from(const options& o);

// The renderer's flags: threads, intermediary submission, sort, culling and occlusion.
void configure(renderer& r, const options& o);

// Fails with unknown_backend or invalid_argument for a bad name (a usage error), otherwise with
// what the backend or scene reported.
result<session> open_session(const options& o);

// The exit status for open_session's failure: 2 for a bad name, 1 otherwise.
int open_failure_code(const error& e);

// GPU pass times as the backend reported them after a measured frame.
struct gpu_frame {
    std::uint64_t frame = 0;
    std::vector<gpu_pass_time> passes;
};

struct measurement {
    run_result result;
    std::vector<profiler::trace_event> events;  // with tracing on
    std::vector<gpu_frame> gpu;                 // with tracing on
    profiler::clock::time_point epoch;          // when measuring began
    std::thread::id main_thread;                // the thread that built the frames
};

// Renders o.warmup + o.frames frames; `tick` is called after each with the frames done.
result<measurement> measure(session& s, const options& o, bool trace, const std::function<void(std::uint32_t)>& tick);

}  // namespace pace::pacemark
