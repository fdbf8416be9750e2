// The backend command list: the one place a command is defined. Each PACE_FIELDS_<name>(F)
// expands F(type, field) per field; PACE_COMMAND_LIST(X) names every command in order with the
// scope it may appear in (commands.hpp's command_scope).
// Everything else (structs, recorder, dispatcher, null backend, text dump and parse, hashing,
// the validating layer's scope checks, the Vulkan backend's routing of draw-level commands) is
// generated from these lines, so adding a command is one edit here plus its backend handlers.
//
// Field types: std::uint32_t, std::int32_t, std::uint64_t, float, glm::vec4, the handle types,
// and blob (bytes in the stream's data arena: labels, uploaded instance data).

#define PACE_FIELDS_begin_pass(F) \
    F(render_target_handle, target) F(std::uint32_t, clear_flags) F(glm::vec4, clear_color) \
    F(float, clear_depth) F(blob, label)
#define PACE_FIELDS_end_pass(F)
#define PACE_FIELDS_set_viewport(F) \
    F(std::int32_t, x) F(std::int32_t, y) F(std::int32_t, width) F(std::int32_t, height)
#define PACE_FIELDS_set_scissor(F) \
    F(std::uint32_t, enabled) F(std::int32_t, x) F(std::int32_t, y) F(std::int32_t, width) \
    F(std::int32_t, height)
#define PACE_FIELDS_bind_pipeline(F) F(pipeline_handle, pipeline)
#define PACE_FIELDS_bind_vertex_buffer(F) \
    F(std::uint32_t, stream) F(buffer_handle, buffer) F(std::uint64_t, offset)
#define PACE_FIELDS_bind_index_buffer(F) \
    F(buffer_handle, buffer) F(std::uint64_t, offset) F(std::uint32_t, format)
#define PACE_FIELDS_bind_parameters(F) F(parameter_block_handle, parameters)
#define PACE_FIELDS_bind_instances(F) F(buffer_handle, buffer) F(std::uint64_t, offset)
#define PACE_FIELDS_set_pass_constants(F) F(blob, data)
#define PACE_FIELDS_update_buffer(F) F(buffer_handle, buffer) F(std::uint64_t, offset) F(blob, data)
#define PACE_FIELDS_draw_indexed(F) \
    F(std::uint32_t, index_count) F(std::uint32_t, first_index) F(std::int32_t, base_vertex) \
    F(std::uint32_t, instance_count) F(std::uint32_t, first_instance)
#define PACE_FIELDS_debug_group_begin(F) F(blob, label)
#define PACE_FIELDS_debug_group_end(F)
#define PACE_FIELDS_timestamp(F) F(std::uint32_t, query)
// Starts a self-contained range of a pass's draws: it binds everything it draws with, inheriting
// only the pass's viewport, scissor and constants, so a backend may record it apart from the
// rest (Vulkan: a secondary command buffer per range, recorded by workers side by side).
#define PACE_FIELDS_begin_range(F) F(std::uint32_t, index)
// GPU work (indirect.hpp, barrier.hpp). A compute pipeline is bound, and compute work
// dispatched, outside passes; storage buffers are bound for the compute work outside passes and
// for the draws inside (each scope binds its own). Indirect draws read their arguments, and the
// count variant its draw count, from storage buffers.
#define PACE_FIELDS_bind_compute_pipeline(F) F(pipeline_handle, pipeline)
// size 0: from offset to the end of the buffer.
#define PACE_FIELDS_bind_storage(F) \
    F(std::uint32_t, slot) F(buffer_handle, buffer) F(std::uint64_t, offset) F(std::uint64_t, size)
#define PACE_FIELDS_dispatch(F) F(std::uint32_t, x) F(std::uint32_t, y) F(std::uint32_t, z)
#define PACE_FIELDS_dispatch_indirect(F) F(buffer_handle, buffer) F(std::uint64_t, offset)
// stride 0: the records lie side by side (sizeof(draw_indexed_arguments)).
#define PACE_FIELDS_draw_indexed_indirect(F) \
    F(buffer_handle, buffer) F(std::uint64_t, offset) F(std::uint32_t, draw_count) F(std::uint32_t, stride)
#define PACE_FIELDS_draw_indexed_indirect_count(F)                                                   \
    F(buffer_handle, buffer) F(std::uint64_t, offset) F(buffer_handle, count_buffer) F(std::uint64_t, count_offset) \
    F(std::uint32_t, max_draws) F(std::uint32_t, stride)
// before, after: access:: bits.
#define PACE_FIELDS_barrier(F) F(std::uint32_t, before) F(std::uint32_t, after)
// Sets size bytes from offset (size 0: to the end) to the 32-bit value: counters zeroed.
#define PACE_FIELDS_fill_buffer(F) \
    F(buffer_handle, buffer) F(std::uint64_t, offset) F(std::uint64_t, size) F(std::uint32_t, value)
// Between passes, ordered with the work around them: a parameter block's constants rewritten
// from their start (data: at most the block's size), and a region of a texture's texels (level
// 0, rows from y, in memory order; data: width * height texels of its format).
// Copies size bytes between buffers (a GPU-written counter into a mapped buffer, to read a few
// frames later without waiting: see barrier.hpp's host_read).
#define PACE_FIELDS_copy_buffer(F)                                                                   \
    F(buffer_handle, source) F(std::uint64_t, source_offset) F(buffer_handle, destination) \
    F(std::uint64_t, destination_offset) F(std::uint64_t, size)
// Copies the depth of a render target (render_target_handle{}: the default target) into a
// buffer at offset: one float per pixel, rows in memory order (row 0 first, as read_pixels), for
// compute work to read (the occlusion culling's depth pyramid). Outside passes; the target's
// depth is depth32f with one sample.
#define PACE_FIELDS_copy_depth(F) F(render_target_handle, target) F(buffer_handle, buffer) F(std::uint64_t, offset)
#define PACE_FIELDS_update_parameters(F) F(parameter_block_handle, parameters) F(blob, data)
#define PACE_FIELDS_update_texture(F)                                                                 \
    F(texture_handle, texture) F(std::uint32_t, x) F(std::uint32_t, y) F(std::uint32_t, width) \
    F(std::uint32_t, height) F(blob, data)

#define PACE_COMMAND_LIST(X)                  \
    X(begin_pass, opens_pass)                 \
    X(end_pass, closes_pass)                  \
    X(set_viewport, in_pass)                  \
    X(set_scissor, in_pass)                   \
    X(bind_pipeline, in_pass)                 \
    X(bind_vertex_buffer, in_pass)            \
    X(bind_index_buffer, in_pass)             \
    X(bind_parameters, anywhere)              \
    X(bind_instances, in_pass)                \
    X(set_pass_constants, outside_ranges)     \
    X(update_buffer, outside_ranges)          \
    X(draw_indexed, in_pass)                  \
    X(debug_group_begin, anywhere)            \
    X(debug_group_end, anywhere)              \
    X(timestamp, outside_ranges)              \
    X(begin_range, in_pass)                   \
    X(bind_compute_pipeline, between_passes)  \
    X(bind_storage, anywhere)                 \
    X(dispatch, between_passes)               \
    X(dispatch_indirect, between_passes)      \
    X(draw_indexed_indirect, in_pass)         \
    X(draw_indexed_indirect_count, in_pass)   \
    X(barrier, between_passes)                \
    X(fill_buffer, between_passes)            \
    X(copy_buffer, between_passes)            \
    X(copy_depth, between_passes)             \
    X(update_parameters, between_passes)      \
    X(update_texture, between_passes)
