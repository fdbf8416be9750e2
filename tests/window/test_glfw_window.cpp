// The glfw context in a real window (under Xvfb in CI): it renders the Pacemark frame, shows
// it, and its read-back equals the headless image of the same frame.
#include <gtest/gtest.h>

#include "pace/gl/gl_backend.hpp"
#include "pacemark_scene.hpp"

namespace pace {
namespace {

result<image_rgba8> render_frame(const std::string& context, std::uint32_t frames, std::uint64_t& errors) {
    auto made = gl::make_gl_backend({.width = 320, .height = 180, .context = context, .validation = true});
    if (!made) return made.err();
    backend& b = **made;
    auto s = pacemark::scene::create(b, {.instances = 8000, .width = 320, .height = 180});
    if (!s) return s.err();
    for (std::uint32_t f = 0; f < frames; ++f) {
        (*s)->set_frame(f);
        if (status st = (*s)->renderer().render(); !st) return st.err();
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

TEST(glfw_window, without_a_display_the_error_suggests_the_headless_contexts) {
    const char* display = std::getenv("DISPLAY");
    const std::string saved = display ? display : "";
    unsetenv("DISPLAY");
    auto made = gl::make_gl_backend({.width = 64, .height = 64, .context = "glfw"});
    if (!saved.empty()) setenv("DISPLAY", saved.c_str(), 1);
    ASSERT_FALSE(made.ok());
    EXPECT_NE(made.err().message.find("--context osmesa or --context egl"), std::string::npos) << made.err().message;
}

}  // namespace
}  // namespace pace
