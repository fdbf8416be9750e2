/// \file
/// The logger: every message Pace emits has a level and a code from one enumerated list, and goes
/// to one callback the application may replace (default: stderr for warnings and errors).
#pragma once

#include <cstdint>
#include <functional>
#include <string_view>

namespace pace {

/// How much a message matters; the logger drops what is below its level.
enum class log_level : std::uint8_t { debug, info, warning, error };

/// Every message code, once. Tests match on codes, never on message text.
#define PACE_LOG_CODES(X)                                                                     \
    X(ok)                                                                                     \
    X(invalid_argument)                                                                       \
    X(stale_handle)                                                                           \
    X(invalid_handle)                                                                         \
    X(out_of_range)                                                                           \
    X(unknown_backend)                                                                        \
    X(device_creation_failed)                                                                 \
    X(unsupported)                                                                            \
    X(file_not_found)                                                                         \
    X(parse_error)                                                                            \
    X(io_error)                                                                               \
    X(input_too_large)                                                                        \
    X(over_budget)                                                                            \
    X(invalid_path)                                                                           \
    X(nesting_too_deep)                                                                       \
    X(number_out_of_range)                                                                    \
    /* Frame captures (capture/): a manifest that is not one, a range outside the data file, */ \
    /* a resource naming one that is not an earlier resource of the right kind. */             \
    X(capture_format)                                                                         \
    X(capture_data_range)                                                                     \
    X(capture_reference)                                                                      \
    /* Work shared between processes (distributed/): no answer from a peer in time, a peer */ \
    /* that reported a failure. */                                                            \
    X(timed_out)                                                                              \
    X(peer_failed)                                                                            \
    /* The validating layer's checks (validating_backend.hpp), one code each. */              \
    X(validate_texture_size)                                                                  \
    X(validate_texture_data)                                                                  \
    X(validate_target_size)                                                                   \
    X(validate_resize_in_frame)                                                               \
    X(validate_parameters_mismatch)                                                           \
    X(validate_target_texture_owned)                                                          \
    X(validate_target_attachment)                                                             \
    X(validate_update_inside_pass)                                                            \
    X(validate_pass_inside_pass)                                                              \
    X(validate_end_pass_outside_pass)                                                         \
    X(validate_stream_ends_inside_pass)                                                       \
    X(validate_command_outside_pass)                                                          \
    X(validate_command_inside_range)                                                          \
    X(validate_viewport)                                                                      \
    X(validate_scissor)                                                                       \
    X(validate_vertex_stream)                                                                 \
    X(validate_buffer_offset)                                                                 \
    X(validate_index_format)                                                                  \
    X(validate_pass_constants_size)                                                           \
    X(validate_draw_without_pipeline)                                                         \
    X(validate_draw_without_index_buffer)                                                     \
    X(validate_draw_index_range)                                                              \
    X(validate_draw_instance_range)                                                           \
    X(validate_debug_group_unbalanced)                                                        \
    X(validate_command_inside_pass)                                                           \
    X(validate_pipeline_kind)                                                                 \
    X(validate_storage_binding)                                                               \
    X(validate_buffer_kind)                                                                   \
    X(validate_indirect_range)                                                                \
    X(validate_dispatch)                                                                      \
    X(validate_barrier)                                                                       \
    X(validate_read_in_frame)                                                                 \
    X(backend_message)                                                                        \
    X(frame_info)

/// What a message or error is about: every message has one (tests and tools match on them).
enum class log_code : std::uint16_t {
#define PACE_LOG_CODE_ENUM(name) name,
    PACE_LOG_CODES(PACE_LOG_CODE_ENUM)
#undef PACE_LOG_CODE_ENUM
};

/// The code's name, as messages print it.
std::string_view to_string(log_code code);
/// The level's name, as messages print it.
std::string_view to_string(log_level level);

/// Where messages go: the application's sink.
using logger_fn = std::function<void(log_level, log_code, std::string_view message)>;

/// Replaces the process-wide logger; an empty function restores the default.
void set_logger(logger_fn fn);
/// Logs a message through the sink (stderr by default) when `level` is at or above the set level.
void log(log_level level, log_code code, std::string_view message);

}  // namespace pace
