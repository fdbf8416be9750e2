// Backends on what the application lends them, headless.
// - gl on the application's own context (context "current"): the application made an OSMesa
//   context and its colour buffer, and keeps it current. Pace's frame equals the one its own
//   osmesa context draws, and lands in the application's default framebuffer (the buffer the
//   application handed OSMesa).
// - vk on the application's instance, physical device, device and queue: it draws the frame its
//   own device draws, through the application's validation layer without a message, and leaves
//   the application's objects alive and usable.
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <vector>

#include "../support/app_vulkan.hpp"
#include "pace/gl/gl_backend.hpp"
#include "pace/scenes/pacemark_scene.hpp"
#include "pace/vk/vk_backend.hpp"

namespace pace {
namespace {

constexpr std::uint32_t w = 160, h = 90;

image_rgba8 pacemark_frame(backend& b) {
    auto s = pacemark::scene::create(b, {.instances = 2000, .width = w, .height = h});
    EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.err().message);
    if (!s) return {};
    (*s)->set_frame(3);
    EXPECT_TRUE((*s)->renderer().render().ok());
    auto img = b.read_pixels({});
    EXPECT_TRUE(img.ok());
    EXPECT_TRUE(b.finish().ok());
    EXPECT_EQ(b.counters().errors, 0u);
    return img ? *img : image_rgba8{};
}

TEST(app_context, a_backend_on_the_current_context_draws_into_its_default_framebuffer) {
    gl::register_gl_backend();
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
    OSMesaContext app = OSMesaCreateContextAttribs(attribs, nullptr);
    ASSERT_NE(app, nullptr);
    std::vector<std::uint8_t> window(std::size_t(w) * h * 4, 7);  // the application's "window"
    ASSERT_TRUE(OSMesaMakeCurrent(app, window.data(), GL_UNSIGNED_BYTE, w, h));

    image_rgba8 on_app;
    {
        auto b = make_backend("gl", {.width = w, .height = h, .context = "current", .validation = true, .validate = true});
        ASSERT_TRUE(b.ok()) << b.err().message;
        EXPECT_EQ((*b)->device().version.find("OpenGL 4.5"), 0u) << (*b)->device().version;
        on_app = pacemark_frame(**b);
    }
    EXPECT_EQ(OSMesaGetCurrentContext(), app) << "the application's context stays current";
    // OSMesa's rows run bottom to top, as Pace's memory order does.
    EXPECT_EQ(window, on_app.pixels) << "the frame is in the application's default framebuffer";
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(app);

    auto own = make_backend("gl", {.width = w, .height = h, .context = "osmesa", .validation = true, .validate = true});
    ASSERT_TRUE(own.ok());
    EXPECT_EQ(pacemark_frame(**own).pixels, on_app.pixels);
}

TEST(app_context, without_a_current_context_the_error_says_what_to_do) {
    gl::register_gl_backend();
    auto b = make_backend("gl", {.width = 16, .height = 16, .context = "current"});
    ASSERT_FALSE(b.ok());
    EXPECT_NE(b.err().message.find("no GL context (EGL, GLX or OSMesa) is current"), std::string::npos) << b.err().message;
}

TEST(app_vulkan, a_backend_on_the_applications_device_draws_its_own_devices_frame) {
    test::app_vulkan app;
    ASSERT_NE(app.instance, VK_NULL_HANDLE);
    ASSERT_TRUE(app.make_device(false));
    image_rgba8 lent;
    {
        auto b = vk::make_vk_backend_on({.width = w, .height = h, .validate = true},
                                        {.instance = app.instance, .physical_device = app.gpu, .device = app.device,
                                         .queue_family = app.family, .queue = app.queue});
        ASSERT_TRUE(b.ok()) << b.err().message;
        lent = pacemark_frame(**b);
    }
    for (const std::string& m : app.messages) ADD_FAILURE() << m;
    EXPECT_EQ(vkDeviceWaitIdle(app.device), VK_SUCCESS) << "the application's device outlives the backend";

    auto own = vk::make_vk_backend({.width = w, .height = h, .validation = true, .validate = true});
    ASSERT_TRUE(own.ok());
    EXPECT_EQ(pacemark_frame(**own).pixels, lent.pixels);
}

TEST(app_vulkan, what_an_application_lends_is_checked) {
    test::app_vulkan app;
    ASSERT_TRUE(app.make_device(false));
    auto no_instance = vk::make_vk_backend_on({}, {.device = app.device});
    ASSERT_FALSE(no_instance.ok());
    EXPECT_NE(no_instance.err().message.find("instance"), std::string::npos) << no_instance.err().message;
    auto no_queue = vk::make_vk_backend_on({}, {.instance = app.instance, .physical_device = app.gpu, .device = app.device});
    ASSERT_FALSE(no_queue.ok());
    EXPECT_NE(no_queue.err().message.find("physical device and queue"), std::string::npos) << no_queue.err().message;
    auto bad_family = vk::make_vk_backend_on({}, {.instance = app.instance, .physical_device = app.gpu, .device = app.device,
                                                  .queue_family = 99, .queue = app.queue});
    ASSERT_FALSE(bad_family.ok());
    EXPECT_NE(bad_family.err().message.find("queue family 99"), std::string::npos) << bad_family.err().message;
}

}  // namespace
}  // namespace pace
