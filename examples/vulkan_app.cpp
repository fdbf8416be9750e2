// vulkan_app: the application's own Vulkan instance and window surface, with a crowd Pace
// draws there. Pace builds the device and the swapchain on the application's surface and
// presents; the application keeps its instance and surface and destroys them after.
//   vulkan_app [--frames N] [--resize WxH] [--out PNG]
#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <pace/vk/vk_backend.hpp>

#include "example_crowd.hpp"

namespace {
pace::extent2d framebuffer{1280, 720};
void on_resize(GLFWwindow*, int w, int h) { framebuffer = {std::uint32_t(w), std::uint32_t(h)}; }
}  // namespace

int main(int argc, char** argv) {
    example::options o;
    if (!example::parse(argc, argv, o))
        return std::fprintf(stderr, "usage: vulkan_app [--frames N] [--resize WxH] [--out PNG]\n"), 2;
    if (!glfwInit() || !glfwVulkanSupported())
        return std::fprintf(stderr, "vulkan_app: GLFW cannot open a Vulkan window here (is DISPLAY set?)\n"), 1;
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    GLFWwindow* window = glfwCreateWindow(int(framebuffer.width), int(framebuffer.height), "Pace on my surface", nullptr, nullptr);
    glfwSetFramebufferSizeCallback(window, on_resize);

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
        auto made = pace::vk::make_vk_backend_on({.width = framebuffer.width, .height = framebuffer.height},
                                                 {.instance = instance, .surface = surface});
        if (!made) return std::fprintf(stderr, "vulkan_app: %s\n", made.err().message.c_str()), 1;
        pace::backend& b = **made;
        pace::scene_database db(b);
        pace::renderer r(b, db);
        example::crowd crowd;
        if (pace::status s = crowd.build(b, db, r, 3000); !s)
            return std::fprintf(stderr, "vulkan_app: %s\n", s.err().message.c_str()), 1;
        for (std::uint64_t f = 0; (o.frames == 0 || f < o.frames) && !glfwWindowShouldClose(window); ++f) {
            if (o.resize.width && f == o.frames / 2) glfwSetWindowSize(window, int(o.resize.width), int(o.resize.height));
            glfwPollEvents();
            // The surface's size is the window's: Pace's frame (and swapchain) follow it.
            if (framebuffer != r.size() && framebuffer.width && framebuffer.height)
                if (pace::status s = r.resize(framebuffer.width, framebuffer.height); !s) {
                    std::fprintf(stderr, "vulkan_app: %s\n", s.err().message.c_str());
                    code = 1;
                    break;
                }
            crowd.update(f, r.size());
            if (pace::status s = r.render(); !s) {
                std::fprintf(stderr, "vulkan_app: %s\n", s.err().message.c_str());
                code = 1;
                break;
            }
        }
        std::printf("vulkan_app: %llu frames of %u instances, %u draws, last frame %ux%u, %llu swapchain(s)\n",
                    static_cast<unsigned long long>(r.frame_index()), r.stats().visible_instances, r.stats().draws,
                    r.size().width, r.size().height, static_cast<unsigned long long>(pace::vk::swapchains_built(b)));
        if (!o.out.empty()) {
            auto image = b.read_pixels({});
            if (!image || !pace::write_png(*image, o.out)) std::fprintf(stderr, "vulkan_app: cannot write %s\n", o.out.c_str()), code = 1;
        }
    }  // the backend goes before the surface and instance it was lent
    vkDestroySurfaceKHR(instance, surface, nullptr);
    vkDestroyInstance(instance, nullptr);
    glfwDestroyWindow(window);
    glfwTerminate();
    return code;
}
