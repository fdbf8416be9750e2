// The backend API list: the one place a backend call is defined. Each line is
//   X(return type, name, (parameters), (arguments), qualifier)
// The abstract backend (backend.hpp), the render thread's forwarder (render_thread.hpp) and the
// validating layer (validating_backend.hpp) are generated from these lines, so a call added
// here that a backend, the forwarder or the validator lacks fails to compile. The commands a
// frame's stream carries are listed in command_list.inc.

// Calls the render thread carries out on its thread and waits for. (A backend's name() and
// device() are its identity, fixed at creation, so they are plain members that a wrapper
// answers from a copy rather than calls.)
#define PACE_BACKEND_CALLS(X)                                                                                        \
    X(result<buffer_handle>, create_buffer, (const buffer_desc& desc), (desc), )                                     \
    X(result<texture_handle>, create_texture, (const texture_desc& desc), (desc), )                                  \
    X(result<pipeline_handle>, create_pipeline, (const pipeline_desc& desc), (desc), )                               \
    /* A pipeline of a compute program, bound by bind_compute_pipeline. */                                          \
    X(result<pipeline_handle>, create_compute_pipeline, (const compute_pipeline_desc& desc), (desc), )               \
    /* The vertex format a pipeline reads: the scene checks a mesh drawn with it carries what it reads. */          \
    X(result<vertex_format>, pipeline_vertex_format, (pipeline_handle h), (h), )                                      \
    /* A program from GLSL 450 source, for pipelines to name; it lives as long as the backend. */                    \
    X(status, create_program, (const program_desc& desc), (desc), )                                                  \
    /* What a program reads, built in or the application's, as its compile reflected it. */                         \
    X(result<program_contract>, describe_program, (const std::string& program), (program), )                         \
    X(result<parameter_block_handle>, create_parameter_block, (const parameter_block_desc& desc), (desc), )          \
    X(result<render_target_handle>, create_render_target, (const render_target_desc& desc), (desc), )                \
    X(status, destroy, (buffer_handle h), (h), )                                                                     \
    X(status, destroy, (texture_handle h), (h), )                                                                    \
    X(status, destroy, (pipeline_handle h), (h), )                                                                   \
    X(status, destroy, (parameter_block_handle h), (h), )                                                            \
    X(status, destroy, (render_target_handle h), (h), )                                                              \
    /* The colour texture of a render target, for parameter blocks of later passes to sample. */                     \
    X(result<texture_handle>, target_texture, (render_target_handle target), (target), )                             \
    /* Its depth texture (depth32f, one channel read as .r): a shadow map for later passes. */                       \
    X(result<texture_handle>, target_depth_texture, (render_target_handle target), (target), )                       \
    X(status, update_buffer, (buffer_handle h, std::uint64_t offset, std::span<const std::byte> bytes),              \
      (h, offset, bytes), )                                                                                          \
    /* The bytes of a mapped buffer, to write in place from any thread; valid until it is destroyed. */             \
    X(result<std::span<std::byte>>, map_buffer, (buffer_handle h), (h), )                                            \
    /* size bytes of a buffer from offset (size 0: to its end), as the device last wrote them: what */             \
    /* compute work wrote, read back. Waits for the device first. Between frames only. */                            \
    X(result<std::vector<std::byte>>, read_buffer, (buffer_handle h, std::uint64_t offset, std::uint64_t size),      \
      (h, offset, size), )                                                                                           \
    /* The same, into.size() bytes from offset into `into` (the caller's memory, reused frame to frame). */         \
    X(status, read_buffer_into, (buffer_handle h, std::uint64_t offset, std::span<std::byte> into), (h, offset, into), ) \
    /* The colour of a target (the default target for render_target_handle{}), RGBA8 in memory order, */            \
    /* into `into`, its pixels reused: a fresh frame-sized image faults in every page again, which at */             \
    /* 3840x2160 costs more than the read. backend::read_pixels gives a fresh one. */                               \
    X(status, read_pixels_into, (render_target_handle target, image_rgba8& into), (target, into), )                 \
    X(backend_counters, counters, (), (), const)                                                                     \
    /* The size of the default target: what a pass without a target of its own covers. */                           \
    X(extent2d, default_target_size, (), (), const)                                                                  \
    /* Makes the default target width x height (and the window's swapchain or framebuffer follow); */               \
    /* targets made with a scale follow too, keeping their handles and their textures' handles. */                  \
    /* Waits for the device first. Between frames only. */                                                           \
    X(status, resize, (std::uint32_t width, std::uint32_t height), (width, height), )                               \
    /* Backend-specific figures for the report (e.g. {"gl_calls", 1234}), counted since creation. */                 \
    X(std::vector<named_count>, details, (), (), const)

// Calls of the frame: the render thread hands them over without waiting (execute,
// execute_part) or waits for everything handed over (finish), so each is written by hand there.
#define PACE_BACKEND_FRAME_CALLS(X)                                                                                  \
    /* Executes one frame's stream. Returns the first error met; the rest of the stream still runs */                \
    /* where it can, so one bad handle does not lose the frame. */                                                   \
    X(status, execute, (const command_stream& stream), (stream), )                                                   \
    /* The thesis's intermediary submission: a frame handed over in parts. Every part but the last */                \
    /* goes through execute_part, the last through execute, which ends the frame. A part ends at a */                \
    /* command boundary (the renderer cuts between draw ranges or passes; a pass may span parts). */                 \
    X(status, execute_part, (const command_stream& part), (part), )                                                  \
    /* Waits until the device has finished all submitted work. */                                                    \
    X(status, finish, (), (), )                                                                                      \
    /* GPU time per pass of the latest frame whose timings are available (may lag a few frames). */                  \
    X(std::vector<gpu_pass_time>, gpu_times, (), (), )
