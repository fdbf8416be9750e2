// The Vulkan backend's hold on the API: the instance and its messenger, the physical device and
// the device, the queue Pace records for, device memory, and the entry points of the extensions
// it uses (vk_instance.cpp makes them; an application's device is lent, not owned).
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>
#include <string>

#include "vk_memory.hpp"

namespace pace::vk {

struct vk_context {
    VkInstance instance = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    PFN_vkSetDebugUtilsObjectNameEXT set_object_name = nullptr;
    PFN_vkCmdBeginDebugUtilsLabelEXT begin_label = nullptr;
    PFN_vkCmdEndDebugUtilsLabelEXT end_label = nullptr;
    VkPhysicalDevice gpu = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties gpu_props{};
    VkDevice device = VK_NULL_HANDLE;
    std::uint32_t queue_family = 0;
    VkQueue queue = VK_NULL_HANDLE;
    std::unique_ptr<vk_memory> memory;
    VkCommandPool upload_pool = VK_NULL_HANDLE;  // one-time submits
    PFN_vkCmdPushDescriptorSetKHR push_descriptors = nullptr;
    bool gpu_work = false;    // push descriptors, multi-draw indirect and indirect counts enabled
    bool timestamps = false;  // the queue's timestamps are read per pass

    // Names an object for validation messages and debuggers (when the instance can).
    void name_object(VkObjectType type, std::uint64_t handle, const std::string& name) const;
};

}  // namespace pace::vk
