// pacemark's command line: flags, their defaults, and the usage text.
#pragma once

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "pace/device/backend.hpp"

namespace pace::pacemark {

struct options {
    std::string backend = "gl";
    std::string context;
    std::string device;
    std::uint32_t instances = 8000;
    std::uint32_t frames = 100;
    std::uint32_t warmup = 5;
    std::uint32_t width = 1280;
    std::uint32_t height = 720;
    std::string mesh;
    std::string scene = "pacemark";  // pacemark | showcase | crowd
    bool instances_given = false;    // the crowd's default is 10,000 agents
    bool lod = true;                 // --lod on|off|colors: the crowd's LOD levels
    bool lod_colors = false;         // each agent tinted by its level's colour
    bool orbit = false;              // --camera orbit: the crowd's camera circles
    bool freeze = false;             // the crowd stands still (no update)
    bool animation = true;           // --animation on|off: the crowd's agents play their clips
    std::string shading = "lambert";  // --shading lambert|pbr: the crowd's agents' programs
    bool show_skeleton = false;      // --show-skeleton: the crowd's joints as lines
    float bake_rate = 30.0f;         // --bake-rate: palette frames per clip second
    std::vector<float> lod_pixels;   // --lod-pixels A,B,C: the crowd's thresholds (empty: its own)
    std::uint32_t impostor_views = 64;
    std::uint32_t impostor_elevations = 3;
    std::string config;              // the showcase's renderer configuration (JSON)
    std::string out;
    std::string report;
    std::string dump_stream;
    std::string capture;                      // a folder: the last frame, whole, for pace-replay
    std::string trace;                        // Chrome trace-event JSON of the measured frames
    std::string sweep_key;                    // "instances" or "threads"; empty: no sweep
    std::vector<std::uint32_t> sweep_values;
    std::string mode = "pace";  // pace | ideal | naive
    bool compare = false;
    bool gpu_timers = true;
    std::uint32_t threads = 0;  // 0 = all cores
    std::string sort = "radix";
    std::string culling = "cpu";  // cpu | gpu: where instance sets are culled
    bool occlusion = false;       // --occlusion on: GPU-culled sets culled by occlusion too
    std::uint32_t buildings = 0;  // --buildings N: the crowd scene's N x N grid of buildings
    std::uint32_t devices = 1;    // --devices N: the grid drawn by N devices, composited (devices.hpp)
    std::string split = "sort-last";  // --split: how the devices share the frame
    bool split_given = false;
    std::string distributed;          // --distributed sort-last|sort-first: over MPI (distributed.hpp)
    std::uint64_t memory_budget = 0;  // --memory-budget: bytes a load or a backend may hold (0: 1/32 of memory, budget.hpp)
    double timeout_s = 60.0;          // --timeout: the deadline of every exchange between ranks
    int fault_rank = -1;              // --fault RANK:create|die@F|hang@F: a failure injected on RANK
    std::string fault_kind;
    std::uint64_t fault_frame = 0;
    std::uint32_t intermediary = 0;   // jobs per intermediary submission; 0 = the frame goes whole
    std::string pipeline = "serial";  // serial | threaded (a render thread executes the streams)
    bool list_backends = false;
    bool help = false;
    bool quiet = false;
    bool resubmit = false;     // submit the crowd again every frame (the resubmit stage)
    bool precompiled = false;  // the crowd as a precompiled list
    bool validate = backend_options{}.validate;
    double soak_minutes = 0;  // --soak: render until then (or --frames, when given), sampling memory
    bool frames_given = false;  // the validating layer: on in debug builds, --validate
};

struct parse_outcome {
    std::optional<options> opts;
    std::string error;  // set when opts is empty: names the flag and the problem
};

parse_outcome parse_options(const std::vector<std::string>& args);
std::string usage();

/// Says "pacemark: MESSAGE" on stderr and gives back `code`, the exit status to return.
inline int fail(int code, const std::string& message) {
    std::fprintf(stderr, "pacemark: %s\n", message.c_str());
    return code;
}

}  // namespace pace::pacemark
