// The GL 4.5 backend object. Split by concern: gl_device.cpp (creation, debug output, counters),
// gl_resources.cpp (buffers, textures, targets, parameter blocks), gl_pipelines.cpp (programs,
// vertex arrays, pipelines), gl_execute.cpp (the command stream), gl_timers.cpp (GPU timing).
#pragma once

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pace/gl/gl_api.hpp"
#include "pace/gl/gl_context.hpp"
#include "gl_memory_manager.hpp"
#include "pace/device/backend.hpp"
#include "pace/device/memory_ledger.hpp"
#include "pace/base/handle.hpp"
#include "pace/shaders/program_compiler.hpp"

namespace pace::gl {

inline constexpr std::uint32_t frames_in_flight = 3;
inline constexpr GLuint instance_binding = PACE_INSTANCE_BINDING;  // of the instance records (instance_layout.h)
inline constexpr GLuint max_texture_units = GLuint(parameter_block_desc::max_textures);

struct gl_buffer {
    std::string name;
    buffer_usage usage;
    std::uint64_t size = 0;
    gl_allocation storage;         // pooled, own, or the whole ring
    std::byte* mapped = nullptr;   // dynamic_discardable: persistently mapped ring; mapped: the buffer
    bool pooled = false;
    std::uint64_t charged = 0;     // what the ledger holds for it
};

struct gl_texture {
    GLuint name = 0;
    std::uint32_t width = 0, height = 0;
    texture_format format = texture_format::rgba8;
    bool owned_by_target = false;
    std::uint64_t charged = 0;  // what the ledger holds for it; a target's textures are charged to the target
};

struct gl_target {
    render_target_desc desc;       // as created: a resize rebuilds a scaled target from it
    GLuint fbo = 0;
    texture_handle color;          // absent in a depth-only target
    GLuint depth = 0;              // 0: no depth
    texture_handle depth_texture;  // the same depth, for sampling
    std::uint32_t width = 0, height = 0;
    texture_format format = texture_format::rgba8;
    // Multisampled: fbo draws into the multisample textures; resolve_fbo holds the colour texture
    // the end of each pass resolves into.
    GLuint resolve_fbo = 0, ms_color = 0, ms_depth = 0;
    std::uint64_t charged = 0;  // what the ledger holds for its textures and samples
    GLuint read_fbo() const { return resolve_fbo ? resolve_fbo : fbo; }
};

struct gl_parameters {
    gl_allocation constants;            // as allocated (aligned size)
    std::uint64_t constants_size = 0;   // bytes the program sees
    std::vector<texture_binding> textures;
};

struct gl_pipeline_object {
    GLuint program = 0;
    GLuint vao = 0;
    pipeline_desc desc;  // a compute pipeline's: its name and program only
    std::array<std::uint32_t, vertex_format::max_streams> strides{};
    bool compute = false;
};

struct binding {
    GLuint buffer = 0;
    GLintptr offset = -1;
    GLsizei stride = 0;
    friend bool operator==(const binding&, const binding&) = default;
};

// What GL has bound, as far as this frame knows; -1 / ~0 mean "unknown, set it".
struct state_cache {
    GLuint fbo = ~0u;
    GLuint program = ~0u;
    GLuint vao = ~0u;
    int cull = -1, depth_test = -1, depth_write = -1, depth_func = -1, blend = -1, scissor = -1, srgb = -1;
    std::array<binding, 2> ubo{};  // binding 0: pass constants, 1: material constants
    std::array<binding, max_storage_buffers> storage{};  // bind_storage's slots (stride: the size bound)
    GLuint draw_indirect = 0, parameter = 0, dispatch_indirect = 0;  // indirect argument buffers
    std::array<std::pair<GLuint, GLuint>, max_texture_units> units{};
    std::map<GLuint, std::array<binding, vertex_format::max_streams + 1>> vao_bindings;  // + instance binding
    std::map<GLuint, GLuint> vao_elements;

    // Wanted by the latest binds; applied at draw time.
    std::array<binding, vertex_format::max_streams> vertex{};
    binding instances{};
    GLuint elements = 0;
    std::uint64_t element_offset = 0;
    GLenum element_type = GL_UNSIGNED_INT;
    const gl_pipeline_object* pipeline = nullptr;
    const gl_target* target = nullptr;
};

struct gl_counters {
    std::uint64_t ring_stalls = 0;       // frames that had to wait for the GPU to free a ring region
    std::uint64_t redundant_skipped = 0; // GL state calls the cache dropped
    std::uint64_t dispatches = 0;        // glDispatchCompute(Indirect)
    std::uint64_t indirect_draws = 0;    // glMultiDrawElementsIndirect(Count) calls
    std::uint64_t storage_binds = 0;     // glBindBufferRange of storage buffers
};

// What the application's handles name, the default target, and the samplers blocks share.
struct gl_pools {
    handle_pool<gl_buffer, buffer_tag> buffers;
    handle_pool<gl_texture, texture_tag> textures;
    handle_pool<gl_target, render_target_tag> targets;
    handle_pool<gl_parameters, parameter_block_tag> parameters;
    std::map<std::pair<int, bool>, GLuint> samplers;
    gl_target default_target;
};

// Pipelines by handle and their objects, the programs they link and the vertex arrays.
struct gl_pipeline_cache {
    handle_pool<std::size_t, pipeline_tag> handles;       // index into objects
    std::vector<gl_pipeline_object> objects;
    std::map<std::uint64_t, std::size_t> by_key;          // pipeline_key -> object
    program_set compiled;                                 // built in and the application's (program_compiler.hpp)
    std::map<std::string, GLuint> linked;                 // linked, by name
    std::map<std::vector<std::uint32_t>, GLuint> vaos;    // by encoded vertex format
};

// Frames in flight: their fences and the ring of pass constants (instance data lives in
// dynamic_discardable buffers), the GPU timers, and the frame being executed.
struct gl_frames {
    std::uint32_t slot = 0;
    std::array<GLsync, frames_in_flight> fences{};
    GLuint constants_ring = 0;
    std::byte* constants_mapped = nullptr;
    std::uint64_t constants_slot_size = 64u << 10;
    std::uint64_t constants_used = 0;
    // GPU timers: a few frames of timestamp queries, read back once they are available.
    struct timer_frame {
        std::vector<std::pair<std::string, std::array<GLuint, 2>>> passes;
        bool pending = false;
    };
    static constexpr std::uint32_t timer_frames = 4;
    std::array<timer_frame, timer_frames> timers;
    std::vector<GLuint> free_queries;
    std::uint64_t index = 0;
    std::vector<gpu_pass_time> latest_times;
    // The frame being executed, carried from part to part (execute_part) until execute ends it.
    struct frame_state {
        bool open = false;
        bool in_pass = false;
        std::uint64_t errors_before = 0;
        state_cache cache;
    } state;
};

class gl_device final : public backend {
public:
    static result<std::unique_ptr<backend>> create(const backend_options& options);
    static result<std::unique_ptr<backend>> create_on(std::unique_ptr<gl_context> context, const backend_options& options);
    ~gl_device() override;

    std::string_view name() const override { return "gl"; }
    device_info device() const override { return device_; }
    // Frame F + frames_in_flight waits for frame F's fence before it starts.
    std::uint32_t frame_latency() const override { return frames_in_flight; }

    // Every call of the backend API (backend_api.inc), declared from the list.
    PACE_BACKEND_OVERRIDES
    const gl_context& context() const { return *context_; }



    const gl_counters& gl_stats() const { return stats.gl; }
    std::uint64_t gl_calls() const { return api.calls; }
    void on_debug_message(GLenum source, GLenum type, GLuint id, GLenum severity, const char* message);

private:
    gl_device(std::unique_ptr<gl_context> context, const backend_options& options);
    status init();

public:  // what the walker uses
    // Makes this device's context current on the calling thread (a no-op when it already is):
    // several devices, or a baseline's raw context, may share a thread.
    void bind_context();
    void label(GLenum kind, GLuint name, const std::string& text);
    error report(error e);  // logs and counts an error met while executing
    // After a creation: GL_OUT_OF_MEMORY as an error naming `what`; other GL errors are reported.
    status allocation_error(const std::string& what);

    // resources
    result<gl_target> make_target(const render_target_desc& d);
    void free_framebuffers(gl_target& t);  // its framebuffers and multisample textures (not the pool's textures)
    // Makes `t` again at the size its description gives beside the default target, keeping its
    // textures' handles (parameter blocks name them; GL resolves a handle at each bind).
    status rebuild_target(gl_target& t);
    GLuint sampler_for(const sampler_desc& s);
    // Writes width x height texels at (x, y) of level 0, in the texture's format.
    void upload_texels(const gl_texture& t, std::uint32_t x, std::uint32_t y, std::uint32_t width, std::uint32_t height,
                       const void* texels);
    const gl_target* target_of(render_target_handle h);
    std::uint64_t ring_base(const gl_buffer& b) const;

    // pipelines
    result<GLuint> program_for(const std::string& program);
    GLuint vao_for(const vertex_format& format, std::uint8_t instance_inputs);

    // timers
    void begin_frame_timers();
    void begin_frame();
    status run(const command_stream& stream);  // a frame's part: commands only, the frame stays open
    void pass_timer(const std::string& label, bool begin);
    void end_frame_timers();

    // The parts, each with one job; the walker (gl_execute.cpp) works on them by reference.
    gl_pools pools;
    gl_pipeline_cache pipes;
    gl_frames frames;

    gl_api api;  // the context's functions, counted
    // What the context offers beyond GL 4.5's core.
    struct capabilities {
        GLint ubo_alignment = 256;
        bool indirect_count = false;  // GL 4.6 or ARB_indirect_parameters: draw_indexed_indirect_count
    } caps;
    // What the device counted: the backend's counters and GL's own figures for the report.
    struct counts {
        backend_counters backend;
        gl_counters gl;
    } stats;

private:
    std::unique_ptr<gl_context> context_;
    backend_options options_;
    memory_ledger ledger_;  // what buffers, textures and targets hold, against the budget
    device_info device_;
    std::unique_ptr<gl_memory_manager> pool_;
};

}  // namespace pace::gl
