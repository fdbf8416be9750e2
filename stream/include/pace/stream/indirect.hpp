/// \file
/// The records indirect commands read from a storage buffer, laid out as both APIs read them
/// (VkDrawIndexedIndirectCommand and GL's DrawElementsIndirectCommand are the same 20 bytes;
/// VkDispatchIndirectCommand and GL's dispatch arguments the same 12), so a compute shader
/// writes them as a std430 struct of these members, in this order.
#pragma once

#include <cstdint>

namespace pace {

/// The arguments of one indirect indexed draw, as the device reads them.
struct draw_indexed_arguments {
    std::uint32_t index_count = 0;  ///< indices per instance
    std::uint32_t instance_count = 0;  ///< instances
    std::uint32_t first_index = 0;  ///< first index in the bound index buffer
    std::int32_t base_vertex = 0;  ///< added to each index
    std::uint32_t first_instance = 0;  ///< the first instance record read
};
static_assert(sizeof(draw_indexed_arguments) == 20);

/// The arguments of one indirect dispatch.
struct dispatch_arguments {
    /// workgroups @{
    std::uint32_t x = 1, y = 1, z = 1;
    /// @}
};
static_assert(sizeof(dispatch_arguments) == 12);

/// The limits every backend keeps to (the least Vulkan guarantees, and what GL 4.5 gives).
inline constexpr std::uint32_t max_storage_buffers = 8;           ///< bind_storage slots 0 to 7
inline constexpr std::uint64_t storage_offset_alignment = 256;    ///< of a bind_storage offset
inline constexpr std::uint32_t max_dispatch_groups = 65535;       ///< per dimension
inline constexpr std::uint32_t max_indirect_draws = 1u << 16;     ///< draws of one indirect command

}  // namespace pace
