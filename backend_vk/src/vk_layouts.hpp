// How the Vulkan backend's programs see their resources: one pipeline layout of three descriptor
// sets (the pass constants, a parameter block, storage buffers), and the ring of pass constants
// (vk_pipelines.cpp makes them).
#pragma once

#include <vulkan/vulkan.h>

#include "vk_pools.hpp"

namespace pace::vk {

struct vk_layouts {
    VkDescriptorSetLayout pass_layout = VK_NULL_HANDLE;      // set 0: pass constants (dynamic offset)
    VkDescriptorSetLayout material_layout = VK_NULL_HANDLE;  // set 1: constants + textures
    VkDescriptorSetLayout storage_layout = VK_NULL_HANDLE;   // set 2: storage buffers, pushed
    VkPipelineLayout pipeline_layout = VK_NULL_HANDLE;
    VkDescriptorPool descriptor_pool = VK_NULL_HANDLE;
    VkDescriptorSet pass_set = VK_NULL_HANDLE;
    vk_buffer pass_ring;                                     // frames_in_flight x pass_slot_size
    static constexpr VkDeviceSize pass_slot_size = 64u << 10;
};

}  // namespace pace::vk
