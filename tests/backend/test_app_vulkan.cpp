// A vk backend on the application's instance, physical device, device and queue: it draws the
// frame its own device draws, through the application's validation layer without a message,
// and leaves the application's objects alive and usable.
#include <gtest/gtest.h>

#include "../support/app_vulkan.hpp"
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
