// vulkan_app: the application's own Vulkan instance and window surface, with a crowd Pace
// draws there. Pace builds the device and the swapchain on the application's surface and
// presents; the application keeps its instance and surface and destroys them after.
//   vulkan_app [--frames N] [--resize WxH] [--out PNG]
#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <pace/vk/vk_backend.hpp>

#include "example_window.hpp"

int main(int argc, char** argv) {
    example::options o;
    if (!example::parse(argc, argv, o))
        return std::fprintf(stderr, "usage: vulkan_app [--frames N] [--resize WxH] [--out PNG]\n"), 2;
    if (!glfwInit() || !glfwVulkanSupported())
        return std::fprintf(stderr, "vulkan_app: GLFW cannot open a Vulkan window here (is DISPLAY set?)\n"), 1;
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    const pace::extent2d size = example::start_size;
    GLFWwindow* window = glfwCreateWindow(int(size.width), int(size.height), "Pace on my surface", nullptr, nullptr);

    // The application's instance: Vulkan 1.3 with the extensions its window needs.
    std::uint32_t count = 0;
    const char** extensions = glfwGetRequiredInstanceExtensions(&count);
    const VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO, nullptr, "vulkan_app", 1, nullptr, 0, VK_API_VERSION_1_3};
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    info.enabledExtensionCount = count;
    info.ppEnabledExtensionNames = extensions;
    VkInstance instance = VK_NULL_HANDLE;
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    if (!window || vkCreateInstance(&info, nullptr, &instance) != VK_SUCCESS ||
        glfwCreateWindowSurface(instance, window, nullptr, &surface) != VK_SUCCESS)
        return std::fprintf(stderr, "vulkan_app: no Vulkan 1.3 instance or window surface\n"), 1;
    int code = 0;
    {
        auto made = pace::vk::make_vk_backend_on({.width = size.width, .height = size.height},
                                                 {.instance = instance, .surface = surface});
        if (!made) return std::fprintf(stderr, "vulkan_app: %s\n", made.err().message.c_str()), 1;
        code = example::run("vulkan_app", **made, window, o, nullptr);  // Pace presents to the surface
        std::printf("vulkan_app: %llu swapchain(s)\n", static_cast<unsigned long long>(pace::vk::swapchains_built(**made)));
    }  // the backend goes before the surface and instance it was lent
    vkDestroySurfaceKHR(instance, surface, nullptr);
    vkDestroyInstance(instance, nullptr);
    glfwDestroyWindow(window);
    glfwTerminate();
    return code;
}
