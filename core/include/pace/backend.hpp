// The backend interface: resource creation, execution of a command stream, read-back and
// timers. Nothing below it knows about passes or renderables; nothing above it includes a
// graphics API header. Handles are returned at once; a stale or invalid one is reported.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "pace/buffer.hpp"
#include "pace/command_stream.hpp"
#include "pace/image.hpp"
#include "pace/parameter_block.hpp"
#include "pace/pipeline.hpp"
#include "pace/profiler.hpp"
#include "pace/render_target.hpp"
#include "pace/result.hpp"
#include "pace/texture.hpp"

namespace pace {

struct backend_options {
    std::uint32_t width = 1280;   // size of the default render target
    std::uint32_t height = 720;
    std::string context;          // backend-specific: e.g. "osmesa", "egl", "glfw"
    std::string device;           // backend-specific device choice
    bool validation = false;      // API validation / debug output
    bool gpu_timers = true;       // timestamp queries per pass (on some drivers they serialise work)
};

struct device_info {
    std::string name;     // e.g. the GL_RENDERER or VkPhysicalDeviceProperties::deviceName
    std::string version;  // driver / API version string
};

struct gpu_pass_time {
    std::string pass;
    double ms = 0.0;
};

// Counters every backend keeps; names are stable for the report.
struct backend_counters {
    std::uint64_t frames = 0;
    std::uint64_t commands = 0;
    std::uint64_t draws = 0;
    std::uint64_t errors = 0;    // invalid or stale handles met while executing, API errors
    std::uint64_t warnings = 0;  // API validation warnings
};

// A backend-specific figure for the report (e.g. {"gl_calls", 1234}), counted since creation;
// the names are stable.
struct named_count {
    std::string name;
    std::uint64_t value = 0;
};

class backend {
public:
    virtual ~backend() = default;

    virtual std::string_view name() const = 0;
    virtual device_info device() const = 0;

    virtual result<buffer_handle> create_buffer(const buffer_desc& desc) = 0;
    virtual result<texture_handle> create_texture(const texture_desc& desc) = 0;
    virtual result<pipeline_handle> create_pipeline(const pipeline_desc& desc) = 0;
    virtual result<parameter_block_handle> create_parameter_block(const parameter_block_desc& desc) = 0;
    virtual result<render_target_handle> create_render_target(const render_target_desc& desc) = 0;

    virtual status destroy(buffer_handle h) = 0;
    virtual status destroy(texture_handle h) = 0;
    virtual status destroy(pipeline_handle h) = 0;
    virtual status destroy(parameter_block_handle h) = 0;
    virtual status destroy(render_target_handle h) = 0;

    // The colour texture of a render target, for parameter blocks of later passes to sample.
    virtual result<texture_handle> target_texture(render_target_handle target) = 0;
    // Its depth texture (depth32f, one channel read as .r): a shadow map for later passes.
    virtual result<texture_handle> target_depth_texture(render_target_handle target) = 0;

    virtual status update_buffer(buffer_handle h, std::uint64_t offset, std::span<const std::byte> bytes) = 0;

    // Executes one frame's stream. Returns the first error met; the rest of the stream still runs
    // where it can, so one bad handle does not lose the frame.
    virtual status execute(const command_stream& stream) = 0;
    // The thesis's intermediary submission: a frame handed over in parts. Every part but the
    // last goes through execute_part, the last through execute, which ends the frame; the parts
    // run in order as one frame, so the backend can start on the first while the rest is still
    // being built. A part ends at a command boundary (the renderer cuts between draw ranges or
    // passes; a pass may span parts).
    virtual status execute_part(const command_stream& part) = 0;
    // Waits until the device has finished all submitted work.
    virtual status finish() = 0;

    // The colour of a target (the default target for render_target_handle{}), RGBA8 in memory order.
    virtual result<image_rgba8> read_pixels(render_target_handle target) = 0;

    // GPU time per pass of the latest frame whose timings are available (may lag a few frames).
    virtual std::vector<gpu_pass_time> gpu_times() { return {}; }
    virtual backend_counters counters() const = 0;
    virtual std::vector<named_count> details() const { return {}; }

    // While set, execute records its own phases into `p`: stage::submit (handing the frame to
    // the device: vkQueueSubmit2, glFlush) and stage::present (waiting for a frame slot to come
    // free, and presenting to a window). The renderer sets it around each execute.
    void set_profiler(profiler* p) { profiler_ = p; }

protected:
    profiler* profiler_ = nullptr;
};

}  // namespace pace
