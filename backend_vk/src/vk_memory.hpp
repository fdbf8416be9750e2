// Device memory sub-allocated from a few large blocks per memory type, first fit (no
// allocator library is packaged for Debian). Host-visible blocks stay mapped.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "pace/base/first_fit.hpp"
#include "pace/base/result.hpp"
#include "pace/device/memory_ledger.hpp"

namespace pace::vk {

struct vk_allocation {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize offset = 0;
    VkDeviceSize size = 0;
    std::byte* mapped = nullptr;  // host-visible memory: the allocation's first byte
    std::uint32_t type = 0;
};

class vk_memory {
public:
    static constexpr VkDeviceSize block_size = 32ull << 20;

    // Every allocation is charged to `ledger` first (the budget, and the failures tests inject).
    vk_memory(VkPhysicalDevice gpu, VkDevice device, memory_ledger& ledger);
    ~vk_memory();
    vk_memory(const vk_memory&) = delete;
    vk_memory& operator=(const vk_memory&) = delete;

    // `what` names the buffer or image in the budget's errors.
    result<vk_allocation> allocate(const VkMemoryRequirements& req, VkMemoryPropertyFlags want, std::string_view what);
    void free(const vk_allocation& a);
    std::size_t block_count() const { return blocks_.size(); }

private:
    struct block {
        VkDeviceMemory memory;
        std::uint32_t type;
        std::byte* mapped;
        first_fit ranges;
    };

    VkDevice device_;
    memory_ledger& ledger_;
    VkPhysicalDeviceMemoryProperties props_{};
    VkDeviceSize granularity_ = 1;
    std::vector<block> blocks_;
};

}  // namespace pace::vk
