#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <string>

#include "pace/window/glfw_library.hpp"

#include "vk_barriers.hpp"
#include "vk_device.hpp"
#include "vk_window.hpp"

namespace pace::vk {

result<std::unique_ptr<vk_window>> vk_window::open(std::uint32_t width, std::uint32_t height) {
    auto glfw = glfw_library::acquire();
    if (!glfw)
        return make_error(glfw.err().code, "vk: " + glfw.err().message + "; headless, leave the context empty (offscreen)");
    glfw_errors errors;
    if (!glfwVulkanSupported()) return make_error(log_code::device_creation_failed, "vk: GLFW finds no Vulkan loader for windows");
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    GLFWwindow* w = glfwCreateWindow(int(width), int(height), "Pace (vk)", nullptr, nullptr);
    glfwDefaultWindowHints();  // the hints are the application's too
    if (!w) return make_error(log_code::device_creation_failed, "vk: cannot open a window: " + errors.last());
    auto win = std::make_unique<vk_window>(std::optional<glfw_library>(std::move(*glfw)));
    win->window_ = w;
    return win;
}

std::unique_ptr<vk_window> vk_window::on_surface(VkSurfaceKHR surface, std::uint32_t width, std::uint32_t height) {
    auto win = std::make_unique<vk_window>(std::nullopt);
    win->surface_ = surface;
    win->owns_surface_ = false;
    win->wanted_ = {width, height};
    return win;
}

VkExtent2D vk_window::window_size() const {
    if (!window_) return wanted_;
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(window_, &fw, &fh);
    return {std::uint32_t(fw), std::uint32_t(fh)};
}

vk_window::~vk_window() {
    glfw_errors quiet;
    if (window_) glfwDestroyWindow(window_);
}

std::vector<const char*> vk_window::instance_extensions() {
    std::uint32_t n = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&n);
    return std::vector<const char*>(names, names + n);
}

status vk_window::create_surface(VkInstance instance) {
    if (VkResult r = glfwCreateWindowSurface(instance, window_, nullptr, &surface_); r != VK_SUCCESS)
        return make_error(log_code::device_creation_failed, "vk: cannot create a window surface: " + result_name(r));
    return {};
}

bool vk_window::can_present(VkPhysicalDevice gpu, std::uint32_t family) const {
    VkBool32 ok = VK_FALSE;
    return vkGetPhysicalDeviceSurfaceSupportKHR(gpu, family, surface_, &ok) == VK_SUCCESS && ok == VK_TRUE;
}

status vk_window::create_swapchain(VkPhysicalDevice gpu, VkDevice device) {
    VkSurfaceCapabilitiesKHR caps;
    PACE_VK_TRY(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(gpu, surface_, &caps));
    if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT))
        return make_error(log_code::unsupported, "vk: the window's swapchain images cannot be blitted to");
    std::uint32_t n = 0;
    PACE_VK_TRY(vkGetPhysicalDeviceSurfaceFormatsKHR(gpu, surface_, &n, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(n);
    if (VkResult r = vkGetPhysicalDeviceSurfaceFormatsKHR(gpu, surface_, &n, formats.data()); r < VK_SUCCESS)
        return vk_check(r, "vkGetPhysicalDeviceSurfaceFormatsKHR");
    formats.resize(n);
    VkSurfaceFormatKHR chosen = formats.empty() ? VkSurfaceFormatKHR{VK_FORMAT_B8G8R8A8_UNORM, VK_COLOR_SPACE_SRGB_NONLINEAR_KHR}
                                                : formats[0];
    for (const VkSurfaceFormatKHR& f : formats)
        if (f.format == VK_FORMAT_B8G8R8A8_UNORM || f.format == VK_FORMAT_R8G8B8A8_UNORM) chosen = f;
    extent_ = caps.currentExtent.width != UINT32_MAX ? caps.currentExtent : window_size();
    if (extent_.width == 0 || extent_.height == 0) return {};  // minimised: nothing to present to
    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface_;
    info.minImageCount = caps.maxImageCount ? std::min(caps.minImageCount + 1, caps.maxImageCount) : caps.minImageCount + 1;
    info.imageFormat = chosen.format;
    info.imageColorSpace = chosen.colorSpace;
    info.imageExtent = extent_;
    info.imageArrayLayers = 1;
    info.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    info.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // always available, never tears
    info.clipped = VK_TRUE;
    info.oldSwapchain = swapchain_;
    VkSwapchainKHR next = VK_NULL_HANDLE;
    if (VkResult r = vkCreateSwapchainKHR(device, &info, nullptr, &next); r != VK_SUCCESS)
        return make_error(log_code::device_creation_failed, "vk: vkCreateSwapchainKHR: " + result_name(r));
    if (swapchain_) vkDestroySwapchainKHR(device, swapchain_, nullptr);
    for (VkSemaphore s : ready_) vkDestroySemaphore(device, s, nullptr);
    swapchain_ = next;
    format_ = chosen.format;
    PACE_VK_TRY(vkGetSwapchainImagesKHR(device, swapchain_, &n, nullptr));
    images_.resize(n);
    if (VkResult r = vkGetSwapchainImagesKHR(device, swapchain_, &n, images_.data()); r < VK_SUCCESS)
        return vk_check(r, "vkGetSwapchainImagesKHR");
    images_.resize(n);
    ready_.assign(n, VK_NULL_HANDLE);
    const VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    for (VkSemaphore& s : ready_) PACE_VK_TRY(vkCreateSemaphore(device, &si, nullptr, &s));
    ++builds_;
    return {};
}

void vk_window::destroy(VkInstance instance, VkDevice device) {
    for (VkSemaphore s : ready_) vkDestroySemaphore(device, s, nullptr);
    ready_.clear();
    if (swapchain_) vkDestroySwapchainKHR(device, swapchain_, nullptr);
    swapchain_ = VK_NULL_HANDLE;
    if (surface_ && owns_surface_) vkDestroySurfaceKHR(instance, surface_, nullptr);
    surface_ = VK_NULL_HANDLE;
}

bool vk_window::acquire(VkPhysicalDevice gpu, VkDevice device, VkSemaphore signalled, std::uint32_t& index) {
    if (window_) glfwPollEvents();
    const VkExtent2D size = window_size();
    const bool resized = size.width != extent_.width || size.height != extent_.height;
    if (resized || !swapchain_) {
        (void)vkDeviceWaitIdle(device);  // result ignored: a lost device fails the swapchain's creation next
        if (!create_swapchain(gpu, device) || !swapchain_) return false;
    }
    const VkResult r = vkAcquireNextImageKHR(device, swapchain_, UINT64_MAX, signalled, VK_NULL_HANDLE, &index);
    if (r == VK_ERROR_OUT_OF_DATE_KHR) {
        (void)vkDeviceWaitIdle(device);  // result ignored: a lost device fails the swapchain's creation next
        (void)create_swapchain(gpu, device);
        return false;
    }
    return r == VK_SUCCESS || r == VK_SUBOPTIMAL_KHR;
}

void vk_window::record_blit(VkCommandBuffer cmd, vk_image& frame, std::uint32_t index) {
    auto barrier = [&](VkImage image, VkImageLayout from, VkImageLayout to, VkPipelineStageFlags2 after) {
        const VkImageMemoryBarrier2 b = layout_barrier(image, VK_IMAGE_ASPECT_COLOR_BIT, 1, from, to, after);
        const VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO, nullptr, 0, 0, nullptr, 0, nullptr, 1, &b};
        vkCmdPipelineBarrier2(cmd, &dep);
    };
    barrier(frame.image, frame.layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_NONE);
    frame.layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    // Chained to the acquire semaphore, which the submit waits on at the blit stage.
    barrier(images_[index], VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT);
    const VkImageBlit blit{{VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                           {{0, std::int32_t(frame.height), 0}, {std::int32_t(frame.width), 0, 1}},  // the one flip
                           {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                           {{0, 0, 0}, {std::int32_t(extent_.width), std::int32_t(extent_.height), 1}}};
    vkCmdBlitImage(cmd, frame.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, images_[index],
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_NEAREST);
    barrier(images_[index], VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_NONE);
}

void vk_window::present(VkPhysicalDevice gpu, VkDevice device, VkQueue queue, std::uint32_t index) {
    VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    info.waitSemaphoreCount = 1;
    info.pWaitSemaphores = &ready_[index];
    info.swapchainCount = 1;
    info.pSwapchains = &swapchain_;
    info.pImageIndices = &index;
    const VkResult r = vkQueuePresentKHR(queue, &info);
    if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) {
        (void)vkDeviceWaitIdle(device);  // result ignored: a lost device fails the swapchain's creation next
        (void)create_swapchain(gpu, device);
    }
}

void vk_window::resize(std::uint32_t width, std::uint32_t height) {
    if (!window_) {
        wanted_ = {width, height};  // the application sized its window; the swapchain follows
        return;
    }
    glfwSetWindowSize(window_, int(width), int(height));
    // Let the window system deliver the new size before the next frame asks for it.
    for (int i = 0; i < 50; ++i) {
        glfwWaitEventsTimeout(0.01);
        int fw = 0, fh = 0;
        glfwGetFramebufferSize(window_, &fw, &fh);
        if (std::uint32_t(fw) == width && std::uint32_t(fh) == height) break;
    }
}

}  // namespace pace::vk
