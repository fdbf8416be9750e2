// A GLFW window with a Vulkan surface and a FIFO swapchain. The frame is rendered offscreen as
// always; present() blits it (flipped once: memory row 0 is the bottom of the picture, a
// swapchain image's row 0 is the top) and presents. Resizes and out-of-date swapchains are
// handled by recreating the swapchain.
#pragma once

#include <vulkan/vulkan.h>

#include <memory>
#include <optional>
#include <vector>

#include "pace/window/glfw_library.hpp"
#include "pace/base/result.hpp"

struct GLFWwindow;

namespace pace::vk {

struct vk_image;

class vk_window {
public:
    explicit vk_window(std::optional<glfw_library> glfw) : glfw_(std::move(glfw)) {}
    GLFWwindow* native() const { return window_; }
    // Pace's own GLFW window.
    static result<std::unique_ptr<vk_window>> open(std::uint32_t width, std::uint32_t height);
    // The application's surface (of its own window, which it sizes): presented to, not destroyed.
    static std::unique_ptr<vk_window> on_surface(VkSurfaceKHR surface, std::uint32_t width, std::uint32_t height);
    ~vk_window();

    static std::vector<const char*> instance_extensions();
    status create_surface(VkInstance instance);
    bool can_present(VkPhysicalDevice gpu, std::uint32_t family) const;
    status create_swapchain(VkPhysicalDevice gpu, VkDevice device);
    void destroy(VkInstance instance, VkDevice device);

    // Acquires the next image; false when the swapchain had to be rebuilt (skip presenting).
    bool acquire(VkPhysicalDevice gpu, VkDevice device, VkSemaphore signalled, std::uint32_t& index);
    void record_blit(VkCommandBuffer cmd, vk_image& frame, std::uint32_t index);
    VkSemaphore ready_semaphore(std::uint32_t index) const { return ready_[index]; }
    void present(VkPhysicalDevice gpu, VkDevice device, VkQueue queue, std::uint32_t index);

    void resize(std::uint32_t width, std::uint32_t height);
    std::uint64_t swapchains_built() const { return builds_; }
    VkExtent2D extent() const { return extent_; }

private:
    VkExtent2D window_size() const;  // the framebuffer's pixels: GLFW's, or as the application last resized

    std::optional<glfw_library> glfw_;  // Pace's own window only; goes after it
    GLFWwindow* window_ = nullptr;
    bool owns_surface_ = true;
    VkExtent2D wanted_{};  // the application's surface: the size it last gave
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    VkExtent2D extent_{};
    std::vector<VkImage> images_;
    std::vector<VkSemaphore> ready_;  // per image: rendering done, present may read it
    std::uint64_t builds_ = 0;
};

}  // namespace pace::vk
