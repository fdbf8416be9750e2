// The glfw context in a real window (under Xvfb in CI): it renders the Pacemark frame, shows
// it, and its read-back equals the headless image of the same frame.
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include "pace/gl/gl_backend.hpp"
#include "pace/vk/vk_backend.hpp"
#include "pace/scenes/pacemark_scene.hpp"

namespace pace {
namespace {

// Renders `frames` frames at 320x180, or, with a resize, half of them at 320x180 and the rest at
// the new size.
result<image_rgba8> render_frame(const std::string& context, std::uint32_t frames, std::uint64_t& errors,
                                 extent2d resize_to = {}, extent2d* window_size = nullptr) {
    auto made = gl::make_gl_backend({.width = 320, .height = 180, .context = context, .validation = true});
    if (!made) return made.err();
    backend& b = **made;
    auto s = pacemark::scene::create(b, {.instances = 8000, .width = 320, .height = 180});
    if (!s) return s.err();
    for (std::uint32_t f = 0; f < frames; ++f) {
        if (resize_to.width != 0 && f == frames / 2)
            if (status st = (*s)->resize(resize_to.width, resize_to.height); !st) return st.err();
        (*s)->set_frame(f);
        if (status st = (*s)->renderer().render(); !st) return st.err();
    }
    if (window_size)
        if (auto* window = static_cast<GLFWwindow*>(gl::glfw_window(b))) {
            int w = 0, h = 0;
            glfwGetFramebufferSize(window, &w, &h);
            *window_size = {std::uint32_t(w), std::uint32_t(h)};
        }
    auto img = b.read_pixels({});
    (void)b.finish();
    errors = b.counters().errors;
    return img;
}

TEST(glfw_window, presents_frames_and_reads_back_the_headless_image) {
    std::uint64_t window_errors = 0, headless_errors = 0;
    auto window = render_frame("glfw", 10, window_errors);
    ASSERT_TRUE(window.ok()) << window.err().message;
    auto headless = render_frame("osmesa", 10, headless_errors);
    ASSERT_TRUE(headless.ok()) << headless.err().message;
    EXPECT_EQ(window_errors, 0u);
    EXPECT_EQ(headless_errors, 0u);
    ASSERT_EQ(window->width, headless->width);
    ASSERT_EQ(window->height, headless->height);
    std::size_t differing = 0;
    for (std::size_t i = 0; i < window->pixels.size(); i += 4)
        differing += std::memcmp(&window->pixels[i], &headless->pixels[i], 4) != 0;
    EXPECT_EQ(differing, 0u) << "pixels differ between the window and osmesa";
}

TEST(glfw_window, a_resize_resizes_the_window_and_the_frame_equals_the_headless_one) {
    std::uint64_t window_errors = 0, headless_errors = 0;
    extent2d window_size;
    auto window = render_frame("glfw", 10, window_errors, {400, 300}, &window_size);
    ASSERT_TRUE(window.ok()) << window.err().message;
    EXPECT_EQ(window_size, (extent2d{400, 300}));
    auto headless = render_frame("osmesa", 10, headless_errors, {400, 300});
    ASSERT_TRUE(headless.ok()) << headless.err().message;
    EXPECT_EQ(window_errors, 0u);
    EXPECT_EQ(headless_errors, 0u);
    ASSERT_EQ(window->width, 400u);
    ASSERT_EQ(window->height, 300u);
    EXPECT_EQ(window->pixels, headless->pixels);
}

TEST(glfw_window, without_a_display_the_error_suggests_the_headless_contexts) {
    const char* display = std::getenv("DISPLAY");
    const std::string saved = display ? display : "";
    unsetenv("DISPLAY");
    auto made = gl::make_gl_backend({.width = 64, .height = 64, .context = "glfw"});
    if (!saved.empty()) setenv("DISPLAY", saved.c_str(), 1);
    ASSERT_FALSE(made.ok());
    EXPECT_NE(made.err().message.find("use the osmesa or egl context"), std::string::npos) << made.err().message;
}

TEST(vk_window, swapchain_presents_frames_and_survives_a_resize) {
    std::vector<std::string> messages;
    set_logger([&](log_level level, log_code, std::string_view m) {
        if (level >= log_level::warning) messages.emplace_back(m);
    });
    auto made = vk::make_vk_backend({.width = 320, .height = 180, .context = "glfw", .validation = true});
    ASSERT_TRUE(made.ok()) << made.err().message;
    backend& b = **made;
    auto s = pacemark::scene::create(b, {.instances = 8000, .width = 320, .height = 180});
    ASSERT_TRUE(s.ok());
    for (std::uint32_t f = 0; f < 5; ++f) {
        (*s)->set_frame(f);
        ASSERT_TRUE((*s)->renderer().render().ok());
    }
    EXPECT_EQ(vk::swapchains_built(b), 1u);
    ASSERT_TRUE((*s)->resize(400, 300).ok());  // the window, the swapchain and the offscreen frame
    for (std::uint32_t f = 5; f < 10; ++f) {
        (*s)->set_frame(f);
        ASSERT_TRUE((*s)->renderer().render().ok());
    }
    EXPECT_EQ(vk::swapchains_built(b), 2u) << "the swapchain follows the new window size";
    auto shown = b.read_pixels({});
    ASSERT_TRUE(shown.ok());
    ASSERT_TRUE(b.finish().ok());
    EXPECT_EQ(b.counters().frames, 10u);
    EXPECT_EQ(b.counters().errors, 0u);
    EXPECT_EQ(b.counters().warnings, 0u);
    for (const std::string& m : messages) ADD_FAILURE() << m;
    set_logger({});

    // The offscreen frame is the same as a headless backend's of the new size.
    ASSERT_EQ(shown->width, 400u);
    auto headless = vk::make_vk_backend({.width = 400, .height = 300});
    ASSERT_TRUE(headless.ok());
    auto hs = pacemark::scene::create(**headless, {.instances = 8000, .width = 400, .height = 300});
    ASSERT_TRUE(hs.ok());
    (*hs)->set_frame(9);
    ASSERT_TRUE((*hs)->renderer().render().ok());
    auto expected = (*headless)->read_pixels({});
    ASSERT_TRUE(expected.ok());
    EXPECT_EQ(shown->pixels, expected->pixels);
}

}  // namespace
}  // namespace pace
