// A gl backend on the application's own context (context "current"): the application made an
// OSMesa context and its colour buffer, and keeps it current. Pace's frame equals the one its
// own osmesa context draws, and lands in the application's default framebuffer (the buffer the
// application handed OSMesa).
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <vector>

#include "pace/gl/gl_backend.hpp"
#include "pace/scenes/pacemark_scene.hpp"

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

}  // namespace
}  // namespace pace
