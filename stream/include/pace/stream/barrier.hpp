/// \file
/// Barriers: what a command stream says between GPU work that writes memory and work that reads
/// it. A barrier names the accesses before it and the accesses after it, from this small set;
/// Vulkan turns the pair into stage and access masks (synchronization2), GL into the
/// glMemoryBarrier bits of the accesses after incoherent shader writes. Without one, what a
/// compute pass wrote need not be seen by the draws or dispatches that follow.
#pragma once

#include <cstdint>
#include <string>

namespace pace::access {

inline constexpr std::uint32_t compute_read = 1u << 0;   ///< storage buffers read by compute shaders
inline constexpr std::uint32_t compute_write = 1u << 1;  ///< storage buffers written by compute shaders
inline constexpr std::uint32_t indirect = 1u << 2;       ///< indirect draw and dispatch arguments, draw counts
inline constexpr std::uint32_t vertex_input = 1u << 3;   ///< vertex, index and instance buffers
inline constexpr std::uint32_t graphics_read = 1u << 4;  ///< storage buffers read by vertex and fragment shaders
inline constexpr std::uint32_t transfer = 1u << 5;       ///< update_buffer, fill_buffer, copy_buffer, copy_depth, read_buffer
/// The CPU reading a mapped buffer once the frame is done (frame_latency() frames after it was
/// executed, or after finish()): what the frame wrote there is visible to it then.
inline constexpr std::uint32_t host_read = 1u << 6;
inline constexpr std::uint32_t all = (1u << 7) - 1;  ///< Every kind of access.

/// "compute_write|indirect", for dumps and messages.
std::string to_string(std::uint32_t bits);

}  // namespace pace::access
