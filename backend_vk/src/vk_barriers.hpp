// Barriers that name the stages and accesses each image layout, or each of a command stream's
// access:: bits, is used with, so a barrier waits only for the work that touched the memory and
// blocks only the work that will.
// Pace samples images in vertex, fragment and compute shaders; attachments are written by dynamic rendering;
// transfers are uploads, mipmap blits, read-backs and the window's blit.
#pragma once

#include <vulkan/vulkan.h>

#include "pace/stream/barrier.hpp"

namespace pace::vk {

struct layout_use {
    VkPipelineStageFlags2 stages;
    VkAccessFlags2 reads;
    VkAccessFlags2 writes;
};

// The stages and accesses of a set of access:: bits (barrier.hpp).
inline layout_use use_of_access(std::uint32_t bits) {
    layout_use u{VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_ACCESS_2_NONE};
    if (bits & (access::compute_read | access::compute_write)) u.stages |= VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
    if (bits & access::compute_read) u.reads |= VK_ACCESS_2_SHADER_STORAGE_READ_BIT;
    if (bits & access::compute_write) u.writes |= VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
    if (bits & access::indirect) {
        u.stages |= VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT;
        u.reads |= VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT;
    }
    if (bits & access::vertex_input) {
        u.stages |= VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT | VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT;
        u.reads |= VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_INDEX_READ_BIT;
    }
    if (bits & access::graphics_read) {
        u.stages |= VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
        u.reads |= VK_ACCESS_2_SHADER_STORAGE_READ_BIT;
    }
    if (bits & access::transfer) {
        u.stages |= VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
        u.reads |= VK_ACCESS_2_TRANSFER_READ_BIT;
        u.writes |= VK_ACCESS_2_TRANSFER_WRITE_BIT;
    }
    if (bits & access::host_read) {
        u.stages |= VK_PIPELINE_STAGE_2_HOST_BIT;
        u.reads |= VK_ACCESS_2_HOST_READ_BIT;
    }
    return u;
}

inline layout_use use_of(VkImageLayout layout) {
    switch (layout) {
        case VK_IMAGE_LAYOUT_UNDEFINED: return {VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_ACCESS_2_NONE};
        case VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL:
            return {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT};
        case VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL:
        case VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL:
            return {VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT};
        case VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL:
            // SHADER_READ rather than synchronization2's narrower SHADER_SAMPLED_READ: the same
            // reads here, and the one the best-practices layer expects with this layout. Vertex
            // shaders (bone palettes) and compute shaders sample too.
            return {VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT |
                        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                    VK_ACCESS_2_SHADER_READ_BIT, VK_ACCESS_2_NONE};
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
