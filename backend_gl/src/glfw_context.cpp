// A real window through GLFW. Frames are still rendered into Pace's FBO; present() shows the
// blit the backend made into the window's default framebuffer.
#define GLFW_INCLUDE_NONE
#include <GL/glcorearb.h>
#include <GLFW/glfw3.h>

#include "pace/gl/gl_context.hpp"
#include "pace/window/glfw_library.hpp"

namespace pace::gl {

namespace {

class glfw_context final : public gl_context {
public:
    glfw_context(glfw_library glfw, GLFWwindow* w) : glfw_(std::move(glfw)), window_(w) {}
    ~glfw_context() override {
        glfw_errors quiet;
        glfwDestroyWindow(window_);
    }
    std::string_view name() const override { return "glfw"; }
    void* get_proc(const char* name) const override { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }
    bool make_current() override {
        glfwMakeContextCurrent(window_);
        return glfwGetCurrentContext() == window_;
    }
    void present() override {
        glfwSwapBuffers(window_);
        glfwPollEvents();
    }
    bool is_window() const override { return true; }
    bool should_close() const override { return glfwWindowShouldClose(window_) != 0; }
    void* native_window() const override { return window_; }
    void framebuffer_size(std::uint32_t& w, std::uint32_t& h) const override {
        int fw = 0, fh = 0;
        glfwGetFramebufferSize(window_, &fw, &fh);
        w = std::uint32_t(fw), h = std::uint32_t(fh);
    }

    void resize(std::uint32_t width, std::uint32_t height) override {
        glfwSetWindowSize(window_, int(width), int(height));
        // Let the window system deliver the new size before the next frame's blit asks for it.
        for (int i = 0; i < 50; ++i) {
            glfwWaitEventsTimeout(0.01);
            std::uint32_t fw = 0, fh = 0;
            framebuffer_size(fw, fh);
            if (fw == width && fh == height) break;
        }
    }

private:
    glfw_library glfw_;  // goes after the window
    GLFWwindow* window_;
};

}  // namespace

result<std::unique_ptr<gl_context>> make_glfw_context(const context_request& r) {
    auto glfw = glfw_library::acquire();
    if (!glfw) return make_error(glfw.err().code, "glfw: " + glfw.err().message + "; headless, use the osmesa or egl context");
    glfw_errors errors;
    // The hints are GLFW's global state too: the application's are put back after the window.
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, required_major);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, required_minor);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, r.debug ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
    GLFWwindow* previous = glfwGetCurrentContext();
    GLFWwindow* window = glfwCreateWindow(int(r.width), int(r.height), "Pace", nullptr, nullptr);
    glfwDefaultWindowHints();
    if (!window) {
        const std::string why = errors.last();
        glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
        std::string offered = "no context at all";
        if (GLFWwindow* any = glfwCreateWindow(16, 16, "probe", nullptr, nullptr)) {
            glfwMakeContextCurrent(any);
            auto get_string = reinterpret_cast<PFNGLGETSTRINGPROC>(glfwGetProcAddress("glGetString"));
            if (const GLubyte* s = get_string ? get_string(GL_VERSION) : nullptr) offered = reinterpret_cast<const char*>(s);
            glfwDestroyWindow(any);
            glfwMakeContextCurrent(previous);
        }
        glfwDefaultWindowHints();
        return make_error(log_code::device_creation_failed,
                          "glfw: OpenGL 4.5 core profile requested (" + why + "); the display offers " + offered);
    }
    auto c = std::make_unique<glfw_context>(std::move(*glfw), window);
    if (!c->make_current()) return make_error(log_code::device_creation_failed, "glfw: cannot make the context current");
    glfwSwapInterval(0);  // pacemark measures the renderer, not the display's refresh
    return std::unique_ptr<gl_context>(std::move(c));
}

std::vector<context_kind> context_kinds() {
    return {{"osmesa", "Mesa off-screen (default)", make_osmesa_context},
            {"egl", "EGL surfaceless / device platform", make_egl_context},
            {"zink", "Mesa's zink: GL 4.6 over the Vulkan driver (lavapipe here), EGL surfaceless", make_zink_context},
            {"glfw", "a GLFW window (needs a display)", make_glfw_context},
            {"current", "the application's context, current on the calling thread", make_current_context}};
}

void parse_gl_version(const char* v, int& major, int& minor) {
    major = minor = 0;
    if (!v) return;
    char* end = nullptr;
    major = int(std::strtol(v, &end, 10));
    if (end && *end == '.') minor = int(std::strtol(end + 1, nullptr, 10));
}

}  // namespace pace::gl
