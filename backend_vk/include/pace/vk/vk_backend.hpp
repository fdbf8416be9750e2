// The Vulkan 1.3 backend (libpace_vk). Registers as "vk"; backend_options::device picks a
// physical device by index or by a part of its name; validation enables
// VK_LAYER_KHRONOS_validation with synchronization validation.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "pace/backend_registry.hpp"

namespace pace::vk {

void register_vk_backend();
result<std::unique_ptr<backend>> make_vk_backend(const backend_options& options);
// One line per physical device, "--device N: NAME (Vulkan x.y)".
std::vector<std::string> probe_devices();

// The GLFWwindow* of a vk backend made with context "glfw" (for the application's input
// callbacks), else null.
void* glfw_window(backend& b);
// How often the window's swapchain was built (1 + rebuilds after resizes or out-of-date).
std::uint64_t swapchains_built(backend& b);

}  // namespace pace::vk
