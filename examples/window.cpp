// window: the application's own GLFW window and GL context, with a crowd Pace draws into it.
// The application opens the window, makes its context current and presents; Pace draws each
// frame into the window's framebuffer and follows its size.
//   window [--frames N] [--resize WxH] [--out PNG]
#include <GLFW/glfw3.h>

#include <pace/gl/gl_backend.hpp>

#include "example_crowd.hpp"

namespace {
pace::extent2d framebuffer{1280, 720};
void on_resize(GLFWwindow*, int w, int h) { framebuffer = {std::uint32_t(w), std::uint32_t(h)}; }
}  // namespace

int main(int argc, char** argv) {
    example::options o;
    if (!example::parse(argc, argv, o)) return std::fprintf(stderr, "usage: window [--frames N] [--resize WxH] [--out PNG]\n"), 2;
    if (!glfwInit()) return std::fprintf(stderr, "window: GLFW cannot open a window here (is DISPLAY set?)\n"), 1;
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    GLFWwindow* window = glfwCreateWindow(int(framebuffer.width), int(framebuffer.height), "Pace in my window", nullptr, nullptr);
    if (!window) return std::fprintf(stderr, "window: no OpenGL 4.5 core context\n"), glfwTerminate(), 1;
    glfwMakeContextCurrent(window);
    glfwSetFramebufferSizeCallback(window, on_resize);
    int code = 0;
    {
        auto made = pace::gl::make_gl_backend_on_current_context(
            {.width = framebuffer.width, .height = framebuffer.height},
            [](const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); });
        if (!made) return std::fprintf(stderr, "window: %s\n", made.err().message.c_str()), 1;
        pace::backend& b = **made;
        pace::scene_database db(b);
        pace::renderer r(b, db);
        example::crowd crowd;
        if (pace::status s = crowd.build(b, db, r, 3000); !s) return std::fprintf(stderr, "window: %s\n", s.err().message.c_str()), 1;
        for (std::uint64_t f = 0; (o.frames == 0 || f < o.frames) && !glfwWindowShouldClose(window); ++f) {
            if (o.resize.width && f == o.frames / 2) glfwSetWindowSize(window, int(o.resize.width), int(o.resize.height));
            glfwPollEvents();
            if (framebuffer != r.size() && framebuffer.width && framebuffer.height)
                if (pace::status s = r.resize(framebuffer.width, framebuffer.height); !s) {
                    std::fprintf(stderr, "window: %s\n", s.err().message.c_str());
                    code = 1;
                    break;
                }
            crowd.update(f, r.size());
            if (pace::status s = r.render(); !s) {
                std::fprintf(stderr, "window: %s\n", s.err().message.c_str());
                code = 1;
                break;
            }
            glfwSwapBuffers(window);
        }
        std::printf("window: %llu frames of %u instances, %u draws, last frame %ux%u\n",
                    static_cast<unsigned long long>(r.frame_index()), r.stats().visible_instances, r.stats().draws,
                    r.size().width, r.size().height);
        if (!o.out.empty()) {
            auto image = b.read_pixels({});
            if (!image || !pace::write_png(*image, o.out)) std::fprintf(stderr, "window: cannot write %s\n", o.out.c_str()), code = 1;
        }
    }  // the backend goes while its context is still current
    glfwDestroyWindow(window);
    glfwTerminate();
    return code;
}
