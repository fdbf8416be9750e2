// An application's own Vulkan objects, as a test or an example makes them: a 1.3 instance with
// the validation layer (its messages counted), and optionally a device with the features Pace
// asks of a device it is lent.
#pragma once

#include <vulkan/vulkan.h>

#include <string>
#include <vector>

namespace pace::test {

struct app_vulkan {
    VkInstance instance = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    VkPhysicalDevice gpu = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    std::uint32_t family = 0;
    VkQueue queue = VK_NULL_HANDLE;
    std::vector<std::string> messages;  // validation warnings and errors

    // Extensions beyond debug utils (a window's surface extensions).
    explicit app_vulkan(const std::vector<const char*>& extensions = {});
    ~app_vulkan();
    app_vulkan(const app_vulkan&) = delete;
    app_vulkan& operator=(const app_vulkan&) = delete;
    // A device on the first Vulkan 1.3 GPU, with swapchain when asked; false if none.
    bool make_device(bool swapchain);
};

}  // namespace pace::test
