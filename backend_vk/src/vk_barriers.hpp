// Image layout barriers that name the stages and accesses each layout is used with, so a
// transition waits only for the work that touched the image and blocks only the work that will.
// Pace samples images in fragment shaders only; attachments are written by dynamic rendering;
// transfers are uploads, mipmap blits, read-backs and the window's blit.
#pragma once

#include <vulkan/vulkan.h>

namespace pace::vk {

struct layout_use {
    VkPipelineStageFlags2 stages;
    VkAccessFlags2 reads;
    VkAccessFlags2 writes;
};

inline layout_use use_of(VkImageLayout layout) {
    switch (layout) {
        case VK_IMAGE_LAYOUT_UNDEFINED: return {VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_ACCESS_2_NONE};
        case VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL:
            return {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT};
        case VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL:
            return {VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT};
        case VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL:
            // SHADER_READ rather than synchronization2's narrower SHADER_SAMPLED_READ: the same
            // reads here, and the one the best-practices layer expects with this layout.
            return {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_READ_BIT, VK_ACCESS_2_NONE};
        case VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL:
            return {VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT, VK_ACCESS_2_NONE};
        case VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL:
            return {VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_NONE, VK_ACCESS_2_TRANSFER_WRITE_BIT};
        case VK_IMAGE_LAYOUT_PRESENT_SRC_KHR:  // the present waits on a semaphore, not on a stage
            return {VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_ACCESS_2_NONE};
        default:
            return {VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT};
    }
}

// From `from` to `to`: the earlier use's stages and writes made available, the next use's stages
// and accesses made to wait. `after` adds stages the earlier work ran in that the layout does
// not say (a semaphore's wait stage, for an image just acquired).
// `levels` from `base_level`.
inline VkImageMemoryBarrier2 layout_barrier(VkImage image, VkImageAspectFlags aspect, std::uint32_t levels,
                                            VkImageLayout from, VkImageLayout to,
                                            VkPipelineStageFlags2 after = VK_PIPELINE_STAGE_2_NONE,
                                            std::uint32_t base_level = 0) {
    const layout_use src = use_of(from), dst = use_of(to);
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = src.stages | after;
    b.srcAccessMask = src.writes;
    b.dstStageMask = dst.stages;
    b.dstAccessMask = dst.reads | dst.writes;
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {aspect, base_level, levels, 0, 1};
    return b;
}

}  // namespace pace::vk
