// The application's own window: GLFW initialised, its error callback set and its GL context
// made current by the application. A gl backend on that context ("current") draws there,
// follows a resize, and leaves GLFW as the application set it; Pace's own windows neither
// terminate a GLFW the application initialised nor keep its error callback.
#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include "../support/app_vulkan.hpp"

#include "pace/gl/gl_backend.hpp"
#include "pace/scenes/pacemark_scene.hpp"
#include "pace/vk/vk_backend.hpp"

namespace pace {
namespace {

int not_initialized_errors = 0;  // GLFW_NOT_INITIALIZED: what says whether GLFW is initialised
void app_error_callback(int code, const char*) { not_initialized_errors += code == GLFW_NOT_INITIALIZED; }

GLFWwindow* app_window(int width, int height) {
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    GLFWwindow* w = glfwCreateWindow(width, height, "application", nullptr, nullptr);
    glfwDefaultWindowHints();
    return w;
}

image_rgba8 frames(backend& b, std::uint32_t width, std::uint32_t height, GLFWwindow* window) {
    auto s = pacemark::scene::create(b, {.instances = 4000, .width = 320, .height = 180});
    EXPECT_TRUE(s.ok());
    if (!s) return {};
    for (std::uint64_t f = 0; f < 6; ++f) {
        if (f == 3 && (width != 320 || height != 180)) {
            if (window) {
                glfwSetWindowSize(window, int(width), int(height));
                for (int i = 0; i < 50; ++i) {
                    glfwWaitEventsTimeout(0.01);
                    int fw = 0, fh = 0;
                    glfwGetFramebufferSize(window, &fw, &fh);
                    if (fw == int(width) && fh == int(height)) break;
                }
            }
            EXPECT_TRUE((*s)->resize(width, height).ok());
        }
        (*s)->set_frame(f);
        EXPECT_TRUE((*s)->renderer().render().ok());
        if (window && glfwGetWindowAttrib(window, GLFW_CLIENT_API) != GLFW_NO_API) glfwSwapBuffers(window);  // it presents GL
    }
    auto img = b.read_pixels({});
    EXPECT_TRUE(img.ok());
    EXPECT_TRUE(b.finish().ok());
    EXPECT_EQ(b.counters().errors, 0u);
    return img ? *img : image_rgba8{};
}

TEST(app_window, a_gl_backend_draws_in_the_applications_glfw_window_and_follows_its_resize) {
    gl::register_gl_backend();
    glfwSetErrorCallback(app_error_callback);
    ASSERT_TRUE(glfwInit());
    GLFWwindow* window = app_window(320, 180);
    ASSERT_NE(window, nullptr);
    glfwMakeContextCurrent(window);
    image_rgba8 found, given;
    {
        // Entry points found through GLX, which the application's window uses.
        auto b = make_backend("gl", {.width = 320, .height = 180, .context = "current", .validation = true, .validate = true});
        ASSERT_TRUE(b.ok()) << b.err().message;
        found = frames(**b, 400, 300, window);
    }
    {
        // Or through the application's own loader.
        auto b = gl::make_gl_backend_on_current_context({.width = 320, .height = 180, .validation = true}, [](const char* n) {
            return reinterpret_cast<void*>(glfwGetProcAddress(n));
        });
        ASSERT_TRUE(b.ok()) << b.err().message;
        given = frames(**b, 400, 300, nullptr);
        glfwSetWindowSize(window, 320, 180);
    }
    EXPECT_EQ(glfwGetCurrentContext(), window);
    glfwDestroyWindow(window);
    EXPECT_EQ(glfwSetErrorCallback(nullptr), &app_error_callback) << "the application's callback is its own";
    glfwTerminate();

    auto headless = make_backend("gl", {.width = 320, .height = 180, .context = "osmesa"});
    ASSERT_TRUE(headless.ok());
    const image_rgba8 expected = frames(**headless, 400, 300, nullptr);
    ASSERT_EQ(found.width, 400u);
    EXPECT_EQ(found.pixels, expected.pixels);
    EXPECT_EQ(given.pixels, expected.pixels);
}

TEST(app_window, a_vk_backend_presents_to_the_applications_surface_and_follows_its_resize) {
    glfwSetErrorCallback(app_error_callback);
    ASSERT_TRUE(glfwInit());
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    GLFWwindow* window = glfwCreateWindow(320, 180, "application (vk)", nullptr, nullptr);
    glfwDefaultWindowHints();
    ASSERT_NE(window, nullptr);
    std::uint32_t n = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&n);
    test::app_vulkan app(std::vector<const char*>(names, names + n));
    ASSERT_NE(app.instance, VK_NULL_HANDLE);
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    ASSERT_EQ(glfwCreateWindowSurface(app.instance, window, nullptr, &surface), VK_SUCCESS);
    image_rgba8 shown;
    {
        auto b = vk::make_vk_backend_on({.width = 320, .height = 180, .validate = true}, {.instance = app.instance, .surface = surface});
        ASSERT_TRUE(b.ok()) << b.err().message;
        shown = frames(**b, 400, 300, window);
        EXPECT_EQ(vk::swapchains_built(**b), 2u) << "the swapchain is rebuilt for the new size";
        EXPECT_EQ((*b)->counters().frames, 6u);
    }
    for (const std::string& m : app.messages) ADD_FAILURE() << m;
    vkDestroySurfaceKHR(app.instance, surface, nullptr);  // the application's, destroyed by it
    glfwDestroyWindow(window);
    glfwTerminate();

    auto headless = vk::make_vk_backend({.width = 320, .height = 180});
    ASSERT_TRUE(headless.ok());
    const image_rgba8 expected = frames(**headless, 400, 300, nullptr);
    ASSERT_EQ(shown.width, 400u);
    EXPECT_EQ(shown.pixels, expected.pixels);
}

TEST(app_window, pace_windows_leave_the_applications_glfw_initialised_and_its_callback_set) {
    gl::register_gl_backend();
    vk::register_vk_backend();
    glfwSetErrorCallback(app_error_callback);
    ASSERT_TRUE(glfwInit());
    for (const char* api : {"gl", "vk"}) {
        auto b = make_backend(api, {.width = 64, .height = 64, .context = "glfw"});
        ASSERT_TRUE(b.ok()) << b.err().message;
    }
    EXPECT_EQ(glfwSetErrorCallback(app_error_callback), &app_error_callback);
    not_initialized_errors = 0;
    GLFWwindow* still = app_window(64, 64);  // GLFW is still initialised: a window, no complaint
    EXPECT_NE(still, nullptr);
    EXPECT_EQ(not_initialized_errors, 0);
    glfwDestroyWindow(still);
    glfwTerminate();

    // Where the application never initialised it, Pace's last window terminates it.
    {
        auto b = make_backend("gl", {.width = 64, .height = 64, .context = "glfw"});
        ASSERT_TRUE(b.ok()) << b.err().message;
    }
    not_initialized_errors = 0;
    (void)glfwGetTime();
    EXPECT_EQ(not_initialized_errors, 1) << "GLFW reports it is not initialised";
    glfwSetErrorCallback(nullptr);
}

}  // namespace
}  // namespace pace
