/// \file
/// The backend interface: resource creation, execution of a command stream, read-back and
/// timers. Nothing below it knows about passes or renderables; nothing above it includes a
/// graphics API header. Handles are returned at once; a stale or invalid one is reported.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "pace/stream/barrier.hpp"
#include "pace/device/buffer.hpp"
#include "pace/stream/indirect.hpp"
#include "pace/stream/command_stream.hpp"
#include "pace/base/image.hpp"
#include "pace/device/parameter_block.hpp"
#include "pace/device/pipeline.hpp"
#include "pace/device/program.hpp"
#include "pace/base/profiler.hpp"
#include "pace/device/render_target.hpp"
#include "pace/base/result.hpp"
#include "pace/device/texture.hpp"

#include "pace/device/backend_api.inc"

namespace pace {

/// What a backend is made with: the default target's size, the context or window, the device.
struct backend_options {
    std::uint32_t width = 1280;   ///< size of the default render target
    std::uint32_t height = 720;  ///< size of the default render target
    std::string context{};          ///< backend-specific: where the backend draws (--list-backends lists each)
    std::string device{};           ///< backend-specific device choice
    bool validation = false;      ///< the API's own validation / debug output (Vulkan layers, KHR_debug)
    /// Pace's validating layer around the backend (validating_backend.hpp): every call and command
    /// checked before the backend sees it. On in debug builds; tests and --validate turn it on.
#ifdef NDEBUG
    bool validate = false;
#else
    bool validate = true;
#endif
    bool gpu_timers = true;       ///< timestamp queries per pass (on some drivers they serialise work)
    /// On a software rasterizer (llvmpipe, lavapipe), keep the memory its threads free each frame
    /// instead of handing it back to the system and faulting it in again the next
    /// (rasterizer_memory.hpp: glibc's trim threshold raised, process-wide). Off: the C library's
    /// allocator as the application left it.
    bool keep_rasterizer_memory = true;
    /// The most device memory its buffers, textures and targets may hold together (memory_ledger.hpp);
    /// 0: the process's budget (budget.hpp).
    std::uint64_t memory_budget = 0;
    /// For tests: the Nth device allocation (counting from 0) fails as if the device were out of
    /// memory; -1: none does.
    std::int64_t fail_allocation = -1;
};

/// The device a backend draws on, as the report names it.
struct device_info {
    std::string name{};     ///< e.g. the GL_RENDERER or VkPhysicalDeviceProperties::deviceName
    std::string version{};  ///< driver / API version string
};

/// The GPU time of one pass of a frame.
struct gpu_pass_time {
    std::string pass{};  ///< the pass's name
    double ms = 0.0;  ///< milliseconds
};

/// Counters every backend keeps; names are stable for the report.
struct backend_counters {
    std::uint64_t frames = 0;  ///< frames executed
    std::uint64_t commands = 0;  ///< commands executed
    std::uint64_t draws = 0;  ///< draws issued (an indirect draw counts its records)
    std::uint64_t errors = 0;    ///< invalid or stale handles met while executing, API errors
    std::uint64_t warnings = 0;  ///< API validation warnings
};

/// A backend-specific figure for the report (e.g. {"gl_calls", 1234}), counted since creation;
/// the names are stable.
struct named_count {
    std::string name{};  ///< the figure's name
    std::uint64_t value = 0;  ///< its count
};

/// The backend API: resources made and destroyed, a frame's stream executed, pixels read back.
class backend {
public:
    virtual ~backend() = default;

    /// Its identity, fixed at creation: "gl", "vk", "null", and the device it drives.
    virtual std::string_view name() const = 0;
    /// The device it drives.
    virtual device_info device() const = 0;
    /// How many frames the device may still read a frame's data after its execute() returns: what
    /// frame F reads in a mapped buffer may be rewritten once execute(F + frame_latency()) has
    /// returned. A writer that keeps frame_latency() + 1 regions and writes region F % that
    /// never overwrites bytes in use. Fixed at creation.
    virtual std::uint32_t frame_latency() const = 0;

    /// Every call, generated from backend_api.inc.
#define PACE_BACKEND_VIRTUAL(ret, fn, params, args, qual) virtual ret fn params qual = 0;
    PACE_BACKEND_CALLS(PACE_BACKEND_VIRTUAL)
    PACE_BACKEND_FRAME_CALLS(PACE_BACKEND_VIRTUAL)
#undef PACE_BACKEND_VIRTUAL

    /// The colour of a target as a fresh image (read_pixels_into, into one of its own).
    result<image_rgba8> read_pixels(render_target_handle target) {
        image_rgba8 img;
        if (status s = read_pixels_into(target, img); !s) return s.err();
        return img;
    }

    /// The backend a decorator (the validating layer) wraps, for calls that reach past it to the
    /// backend's own extras (its window); null for a backend that wraps none.
    virtual backend* wrapped() { return nullptr; }

    /// While set, execute records its own phases into `p`: stage::submit (handing the frame to
    /// the device: vkQueueSubmit2, glFlush) and stage::present (waiting for a frame slot to come
    /// free, and presenting to a window). The renderer sets it around each execute.
    void set_profiler(profiler* p) {
        profiler_ = p;
        if (backend* w = wrapped()) w->set_profiler(p);  // the wrapped backend times its own phases
    }

protected:
    profiler* profiler_ = nullptr;  ///< where execute records its phases while set (set_profiler)
};

/// The backend under every decorator around `b`.
inline backend& innermost(backend& b) {
    backend* at = &b;
    while (backend* w = at->wrapped()) at = w;
    return *at;
}

}  // namespace pace

#define PACE_BACKEND_OVERRIDE(ret, fn, params, args, qual) ret fn params qual override;
/// Declares every call of the backend API (backend_api.inc) as an override, in a concrete
/// backend's class body, so a backend restates none of them and a call added to the list is one
/// the backend must define (it fails to link otherwise):
///   class my_device final : public backend { public: PACE_BACKEND_OVERRIDES ... };
#define PACE_BACKEND_OVERRIDES                        \
    PACE_BACKEND_CALLS(PACE_BACKEND_OVERRIDE)         \
    PACE_BACKEND_FRAME_CALLS(PACE_BACKEND_OVERRIDE)
