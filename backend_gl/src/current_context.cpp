// The application's own context: whatever made it (GLFW, SDL, Qt, EGL, OSMesa), it is current
// on the thread that calls the backend, from creation to destruction. Pace draws into its own
// framebuffers as always and blits the frame into the context's default framebuffer; the
// application presents it (swaps buffers) and may draw over it.
#include <EGL/egl.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include "pace/gl/gl_backend.hpp"
#include "pace/gl/gl_context.hpp"

namespace pace::gl {

namespace {

class current_context final : public gl_context {
public:
    current_context(gl_proc_loader get_proc, std::uint32_t w, std::uint32_t h) : get_proc_(get_proc), w_(w), h_(h) {}
    std::string_view name() const override { return "current"; }
    void* get_proc(const char* name) const override { return get_proc_(name); }
    bool make_current() override { return true; }  // the application keeps it current
    bool is_window() const override { return true; }  // the frame goes to its default framebuffer
    void framebuffer_size(std::uint32_t& w, std::uint32_t& h) const override { w = w_, h = h_; }
    void resize(std::uint32_t width, std::uint32_t height) override { w_ = width, h_ = height; }

private:
    gl_proc_loader get_proc_;
    std::uint32_t w_, h_;
};

// GLX, when the process has libGL loaded (GLFW and SDL open it for X11 windows).
using glx_current = void* (*)();
using glx_get_proc = void* (*)(const unsigned char*);
glx_get_proc glx_loader() {
    void* lib = dlopen("libGL.so.1", RTLD_LAZY | RTLD_NOLOAD);
    if (!lib) return nullptr;
    auto current = reinterpret_cast<glx_current>(dlsym(lib, "glXGetCurrentContext"));
    auto get_proc = reinterpret_cast<glx_get_proc>(dlsym(lib, "glXGetProcAddressARB"));
    return current && get_proc && current() ? get_proc : nullptr;
}

void* egl_proc(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }
void* osmesa_proc(const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }
void* glx_proc(const char* name) {
    static const glx_get_proc get = glx_loader();
    return get ? get(reinterpret_cast<const unsigned char*>(name)) : nullptr;
}

}  // namespace

result<std::unique_ptr<gl_context>> make_current_context(const context_request& r, gl_proc_loader get_proc) {
    if (!get_proc) {
        if (eglGetCurrentContext() != EGL_NO_CONTEXT) get_proc = egl_proc;
        else if (glx_loader()) get_proc = glx_proc;
        else if (OSMesaGetCurrentContext()) get_proc = osmesa_proc;
        else
            return make_error(log_code::device_creation_failed,
                              "gl: context 'current': no GL context (EGL, GLX or OSMesa) is current on this thread; make "
                              "the application's context current before creating the backend");
    }
    return std::unique_ptr<gl_context>(std::make_unique<current_context>(get_proc, r.width, r.height));
}

result<std::unique_ptr<gl_context>> make_current_context(const context_request& r) { return make_current_context(r, nullptr); }

}  // namespace pace::gl
