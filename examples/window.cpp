// window: the application's own GLFW window and GL context, with a crowd Pace draws into it.
// The application opens the window, makes its context current and presents; Pace draws each
// frame into the window's framebuffer and follows its size.
//   window [--frames N] [--resize WxH] [--out PNG]
#include <GLFW/glfw3.h>

#include <pace/gl/gl_backend.hpp>

#include "example_window.hpp"

int main(int argc, char** argv) {
    example::options o;
    if (!example::parse(argc, argv, o)) return std::fprintf(stderr, "usage: window [--frames N] [--resize WxH] [--out PNG]\n"), 2;
    if (!glfwInit()) return std::fprintf(stderr, "window: GLFW cannot open a window here (is DISPLAY set?)\n"), 1;
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    const pace::extent2d size = example::start_size;
    GLFWwindow* window = glfwCreateWindow(int(size.width), int(size.height), "Pace in my window", nullptr, nullptr);
    if (!window) return std::fprintf(stderr, "window: no OpenGL 4.5 core context\n"), glfwTerminate(), 1;
    glfwMakeContextCurrent(window);
    int code = 0;
    {
        auto made = pace::gl::make_gl_backend_on_current_context(
            {.width = size.width, .height = size.height},
            [](const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); });
        if (!made) return std::fprintf(stderr, "window: %s\n", made.err().message.c_str()), 1;
        code = example::run("window", **made, window, o, glfwSwapBuffers);  // the application presents
    }  // the backend goes while its context is still current
    glfwDestroyWindow(window);
    glfwTerminate();
    return code;
}
