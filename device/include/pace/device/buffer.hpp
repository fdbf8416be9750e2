/// \file
/// Buffer descriptors. The first five usage values are the thesis's (4.2.3): they tell a backend
/// how often the CPU writes the data and whether it reads it back, which picks the memory it lives
/// in. The sixth, mapped, is memory the CPU writes in place every frame (map_buffer).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "pace/base/result.hpp"

namespace pace {

/// How a buffer is written and read: the backend places it accordingly.
enum class buffer_usage : std::uint8_t {
    static_,              ///< written once, read by the CPU too
    dynamic,              ///< rewritten now and then, read by the CPU too
    static_write_only,    ///< written once at load time, never read back (meshes)
    dynamic_write_only,   ///< rewritten often, never read back
    dynamic_discardable,  ///< rewritten whole every frame: old contents may go (one region per frame in flight)
    /// Persistently mapped, written by the CPU in place (backend::map_buffer) with no copy in
    /// between: the writer keeps apart the bytes frames in flight still read (frame_latency).
    mapped,
};

/// What a buffer holds. A storage buffer is read and written by shaders (std430, bind_storage)
/// and may also hold indirect arguments, draw counts, vertices or instance records: what a
/// compute pass writes, a draw reads.
enum class buffer_kind : std::uint8_t { vertex, index, instance, uniform, storage };

/// The usage's name, as messages print it.
std::string_view to_string(buffer_usage usage);
/// The kind's name, as messages print it.
std::string_view to_string(buffer_kind kind);

/// A buffer to create: its size, its usage, its kind and optional initial bytes.
struct buffer_desc {
    std::string name{};  ///< debug label
    buffer_kind kind = buffer_kind::vertex;  ///< what it holds
    buffer_usage usage = buffer_usage::static_write_only;  ///< how it is written and read
    std::size_t size = 0;                ///< bytes; 0 means initial_data.size()
    std::span<const std::byte> initial_data{};  ///< its first bytes, when given
};

/// The checks every backend makes. checked_size gives the size a buffer gets (desc.size, or its
/// initial data's); check_update says whether `bytes` at `offset` fit in a buffer of `size`.
result<std::uint64_t> checked_size(const buffer_desc& desc);
/// Whether `bytes` at `offset` fit in a buffer of `size`; the error names the buffer.
status check_update(std::string_view name, std::uint64_t size, std::uint64_t offset, std::uint64_t bytes);
/// The bytes read_buffer reads from `offset` of a buffer of `size` (bytes 0: to its end), or the
/// error when they do not lie inside it.
result<std::uint64_t> read_range(std::string_view name, std::uint64_t size, std::uint64_t offset, std::uint64_t bytes);
/// The error of map_buffer on a buffer that was not made with buffer_usage::mapped.
error not_mapped(std::string_view name, buffer_usage usage);

}  // namespace pace
