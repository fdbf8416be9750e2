// What a pacemark run measured, as the JSON report (schema in docs/guide.md) and a short summary.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "options.hpp"
#include "pace/device/backend.hpp"
#include "pace/stream/command_stream.hpp"
#include "pace/base/profiler.hpp"

namespace pace::pacemark {

struct run_result {
    options opts;
    std::string backend;
    device_info device;
    std::uint32_t visible_instances = 0;  // last frame
    std::uint32_t culled_instances = 0;   // last frame: outside the frustum
    std::uint32_t occluded_instances = 0; // last frame: in the frustum, hidden (occlusion culling)
    std::uint32_t gpu_sets = 0;           // last frame: (pass, set) pairs culled on the GPU
    std::uint64_t gpu_counts_frame = 0;   // the frame the GPU-culled sets' counts are of
    std::uint32_t jobs = 0;               // last frame: instances x submeshes drawn
    stream_counts counts;                 // last frame
    // Last frame: visible instances per LOD level, summed over passes (to the coarsest level used).
    std::vector<std::uint32_t> lod_instances;
    std::uint64_t stream_hash = 0;        // last frame's stream
    std::uint64_t frame_hash = 0;         // last frame's stream and instance data
    summary_stats frame_ms;
    std::array<double, stage_count> stage_median_ms{};
    std::uint32_t threads = 1;
    std::uint32_t parts = 1;              // last frame: pieces handed to the backend
    double wall_s = 0;
    // Resident memory just before the first frame, and its peak while the frames ran (KiB).
    std::uint64_t resident_before_kib = 0, resident_peak_kib = 0;
    std::vector<named_count> details_before, details_after;  // backend counters around the measured frames
};

// Backend-specific counters per measured frame (after - before) / frames.
std::vector<std::pair<std::string, double>> details_per_frame(const run_result& r);
// The thesis-style profile: each stage's share of the median frame and the bottleneck named.
std::string profile_text(const run_result& r);
std::string bottleneck(const run_result& r);

// A hash as 0x and sixteen hex digits.
std::string hex64(std::uint64_t v);

nlohmann::json to_json(const run_result& r);
std::string summary(const run_result& r);

}  // namespace pace::pacemark
