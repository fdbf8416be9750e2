/// \file
/// The Vulkan 1.3 backend (libpace_vk). Registers as "vk"; backend_options::device picks a
/// physical device by index or by a part of its name; validation enables
/// VK_LAYER_KHRONOS_validation with synchronization validation.
#pragma once

#include <vulkan/vulkan.h>

#include <memory>
#include <string>
#include <vector>

#include "pace/device/backend_registry.hpp"

namespace pace::vk {

/// Adds "vk" to the backend registry (linking pace::vk does it at start-up).
void register_vk_backend();
/// A Vulkan 1.3 backend on a device of its own (lavapipe where there is no GPU).
result<std::unique_ptr<backend>> make_vk_backend(const backend_options& options);

/// What an application lends a backend of its own Vulkan objects; Pace destroys none of them,
/// and the application keeps them alive until the backend is gone.
struct application_vulkan {
    VkInstance instance = VK_NULL_HANDLE;  ///< Vulkan 1.3 (with its surface's extensions); its layers are its own
    /// A surface of the application's window: Pace builds a swapchain on it and presents each
    /// frame there (the application calls resize when the window's size changes).
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    /// The application's device, or none for Pace to make its own on the instance. Made with
    /// Vulkan 1.3's dynamicRendering and synchronization2 on (and VK_KHR_swapchain with a surface);
    /// the queue is a graphics queue of queue_family (that can present to the surface, if any),
    /// which the application does not submit to from another thread while Pace does.
    VkPhysicalDevice physical_device = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;  ///< the application's device
    std::uint32_t queue_family = 0;  ///< a family of the device's queues with graphics and compute
    VkQueue queue = VK_NULL_HANDLE;  ///< a queue of that family, used by Pace alone while it records
    /// The device was also made with VK_KHR_push_descriptor, multiDrawIndirect, Vulkan 1.2's
    /// drawIndirectCount and 1.3's maintenance4: what compute, storage buffers and indirect draws
    /// need. Without them a stream
    /// that binds storage or draws indirectly is refused.
    bool gpu_work = false;
};
/// A Vulkan backend on the application's instance, device and queue, which it does not destroy.
result<std::unique_ptr<backend>> make_vk_backend_on(const backend_options& options, const application_vulkan& app);
/// One line per physical device, "--device N: NAME (Vulkan x.y)".
std::vector<std::string> probe_devices();

/// The GLFWwindow* of a vk backend made with context "glfw" (for the application's input
/// callbacks), else null.
void* glfw_window(backend& b);
/// How often the window's swapchain was built (1 + rebuilds after resizes or out-of-date).
std::uint64_t swapchains_built(backend& b);

}  // namespace pace::vk
