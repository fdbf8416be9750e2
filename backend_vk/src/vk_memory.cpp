#include "vk_memory.hpp"

#include "vk_check.hpp"

#include <algorithm>
#include <string>

namespace pace::vk {

vk_memory::vk_memory(VkPhysicalDevice gpu, VkDevice device, memory_ledger& ledger) : device_(device), ledger_(ledger) {
    vkGetPhysicalDeviceMemoryProperties(gpu, &props_);
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(gpu, &p);
    // Buffers and images may share a block: keep them bufferImageGranularity apart.
    granularity_ = std::max<VkDeviceSize>(p.limits.bufferImageGranularity, 256);
}

vk_memory::~vk_memory() {
    for (block& b : blocks_) vkFreeMemory(device_, b.memory, nullptr);
}

result<vk_allocation> vk_memory::allocate(const VkMemoryRequirements& req, VkMemoryPropertyFlags want, std::string_view what) {
    std::uint32_t type = UINT32_MAX;
    for (std::uint32_t i = 0; i < props_.memoryTypeCount && type == UINT32_MAX; ++i)
        if ((req.memoryTypeBits & (1u << i)) && (props_.memoryTypes[i].propertyFlags & want) == want) type = i;
    if (type == UINT32_MAX)
        return make_error(log_code::device_creation_failed, std::string(what) + ": no memory type with the properties needed");
    const VkDeviceSize align = std::max(req.alignment, granularity_);
    if (req.size > (VkDeviceSize(1) << 62)) return make_error(log_code::over_budget, std::string(what) + ": no device holds " + std::to_string(req.size) + " bytes");
    const VkDeviceSize need = (req.size + align - 1) / align * align;
    if (status s = ledger_.allocate(need, std::string(what) + " (" + format_bytes(need) + " of device memory)"); !s) return s.err();
    auto refuse = [&](error e) {
        ledger_.free(need);
        return e;
    };
    for (block& b : blocks_)
        if (b.type == type)
            if (auto at = b.ranges.allocate(need, align))
                return vk_allocation{b.memory, *at, need, b.mapped ? b.mapped + *at : nullptr, type};
    block b{VK_NULL_HANDLE, type, nullptr, first_fit(std::max(block_size, need))};
    const VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, nullptr, b.ranges.size(), type};
    if (status s = vk_check(vkAllocateMemory(device_, &info, nullptr, &b.memory), "vkAllocateMemory"); !s)
        return refuse(make_error(s.err().code, std::string(what) + ": " + s.err().message));
    if (props_.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) {
        void* p = nullptr;
        if (status s = vk_check(vkMapMemory(device_, b.memory, 0, VK_WHOLE_SIZE, 0, &p), "vkMapMemory"); !s) {
            vkFreeMemory(device_, b.memory, nullptr);
            return refuse(make_error(s.err().code, std::string(what) + ": " + s.err().message));
        }
        b.mapped = static_cast<std::byte*>(p);
    }
    const VkDeviceSize at = *b.ranges.allocate(need, align);
    blocks_.push_back(std::move(b));
    const block& nb = blocks_.back();
    return vk_allocation{nb.memory, at, need, nb.mapped ? nb.mapped + at : nullptr, type};
}

void vk_memory::free(const vk_allocation& a) {
    auto b = std::find_if(blocks_.begin(), blocks_.end(), [&](const block& x) { return x.memory == a.memory; });
    if (b == blocks_.end() || a.size == 0) return;
    b->ranges.free(a.offset, a.size);
    ledger_.free(a.size);
}

}  // namespace pace::vk
