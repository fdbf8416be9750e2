#include "vk_memory.hpp"

#include <algorithm>
#include <string>

namespace pace::vk {

vk_memory::vk_memory(VkPhysicalDevice gpu, VkDevice device) : device_(device) {
    vkGetPhysicalDeviceMemoryProperties(gpu, &props_);
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(gpu, &p);
    // Buffers and images may share a block: keep them bufferImageGranularity apart.
    granularity_ = std::max<VkDeviceSize>(p.limits.bufferImageGranularity, 256);
}

vk_memory::~vk_memory() {
    for (block& b : blocks_) vkFreeMemory(device_, b.memory, nullptr);
}

result<vk_allocation> vk_memory::allocate(const VkMemoryRequirements& req, VkMemoryPropertyFlags want) {
    std::uint32_t type = UINT32_MAX;
    for (std::uint32_t i = 0; i < props_.memoryTypeCount && type == UINT32_MAX; ++i)
        if ((req.memoryTypeBits & (1u << i)) && (props_.memoryTypes[i].propertyFlags & want) == want) type = i;
    if (type == UINT32_MAX)
        return make_error(log_code::device_creation_failed, "no memory type with the properties needed");
    const VkDeviceSize align = std::max(req.alignment, granularity_);
    const VkDeviceSize need = (req.size + align - 1) / align * align;
    for (block& b : blocks_) {
        if (b.type != type) continue;
        for (std::size_t i = 0; i < b.free.size(); ++i) {
            range& r = b.free[i];
            const VkDeviceSize start = (r.offset + align - 1) / align * align;
            if (start + need > r.offset + r.size) continue;
            vk_allocation a{b.memory, start, need, b.mapped ? b.mapped + start : nullptr, type};
            const range before{r.offset, start - r.offset};
            const range after{start + need, r.offset + r.size - start - need};
            b.free.erase(b.free.begin() + std::ptrdiff_t(i));
            if (after.size) b.free.insert(b.free.begin() + std::ptrdiff_t(i), after);
            if (before.size) b.free.insert(b.free.begin() + std::ptrdiff_t(i), before);
            return a;
        }
    }
    block b{VK_NULL_HANDLE, type, std::max(block_size, need), nullptr, {}};
    const VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, nullptr, b.size, type};
    if (VkResult r = vkAllocateMemory(device_, &info, nullptr, &b.memory); r != VK_SUCCESS)
        return make_error(log_code::device_creation_failed, "vkAllocateMemory failed (" + std::to_string(int(r)) + ")");
    if (props_.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) {
        void* p = nullptr;
        vkMapMemory(device_, b.memory, 0, VK_WHOLE_SIZE, 0, &p);
        b.mapped = static_cast<std::byte*>(p);
    }
    if (b.size > need) b.free.push_back({need, b.size - need});
    blocks_.push_back(std::move(b));
    const block& nb = blocks_.back();
    return vk_allocation{nb.memory, 0, need, nb.mapped, type};
}

void vk_memory::free(const vk_allocation& a) {
    auto b = std::find_if(blocks_.begin(), blocks_.end(), [&](const block& x) { return x.memory == a.memory; });
    if (b == blocks_.end() || a.size == 0) return;
    auto& f = b->free;
    auto it = std::lower_bound(f.begin(), f.end(), a.offset, [](const range& r, VkDeviceSize o) { return r.offset < o; });
    it = f.insert(it, {a.offset, a.size});
    if (it + 1 != f.end() && it->offset + it->size == (it + 1)->offset) {
        it->size += (it + 1)->size;
        f.erase(it + 1);
    }
    if (it != f.begin() && (it - 1)->offset + (it - 1)->size == it->offset) {
        (it - 1)->size += it->size;
        f.erase(it);
    }
}

}  // namespace pace::vk
