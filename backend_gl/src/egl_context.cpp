// EGL without a window: Mesa's surfaceless platform (or a vendor's device platform), a
// configless GL 4.5 core context made current with no surface. Pace renders into FBOs. The
// zink context is the same on Mesa's zink driver (GL 4.6 over the Vulkan driver).
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>

#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>

#include "pace/gl/gl_context.hpp"

namespace pace::gl {

namespace {

bool has_extension(const char* list, const char* name) {
    if (!list) return false;
    const std::size_t n = std::strlen(name);
    for (const char* p = std::strstr(list, name); p; p = std::strstr(p + 1, name))
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

std::string egl_error_name(EGLint e) {
    switch (e) {
        case EGL_SUCCESS: return "EGL_SUCCESS";
        case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
        case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
        case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
        case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
        case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
        case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
        case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
        case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
        default: return "EGL error " + std::to_string(e);
    }
}

class egl_context final : public gl_context {
public:
    egl_context(EGLDisplay d, EGLContext c, std::string_view name) : display_(d), context_(c), name_(name) {}
    ~egl_context() override {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
        eglTerminate(display_);
    }
    std::string_view name() const override { return name_; }
    void* get_proc(const char* name) const override { return reinterpret_cast<void*>(eglGetProcAddress(name)); }
    bool make_current() override { return eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) == EGL_TRUE; }

private:
    EGLDisplay display_;
    EGLContext context_;
    std::string_view name_;
};

// An environment variable set for one scope and put back as it was after it.
class scoped_env {
public:
    scoped_env(const char* name, const char* value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        setenv(name, value, 1);
    }
    ~scoped_env() {
        if (old_) setenv(name_, old_->c_str(), 1);
        else unsetenv(name_);
    }
    scoped_env(const scoped_env&) = delete;
    scoped_env& operator=(const scoped_env&) = delete;

private:
    const char* name_;
    std::optional<std::string> old_;
};

EGLDisplay open_display(std::string& problem) {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_platform_display) {
        problem = "EGL has no eglGetPlatformDisplayEXT";
        return EGL_NO_DISPLAY;
    }
    if (has_extension(client, "EGL_MESA_platform_surfaceless"))
        return get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (has_extension(client, "EGL_EXT_platform_device")) {
        auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
        EGLDeviceEXT devices[8];
        EGLint n = 0;
        if (query_devices && query_devices(8, devices, &n) && n > 0)
            return get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr);
    }
    problem = "EGL offers neither the surfaceless nor the device platform";
    return EGL_NO_DISPLAY;
}

// `name` is the context's (egl or zink), in its messages; `driver`, when given, is the Mesa
// driver the display is initialized on.
result<std::unique_ptr<gl_context>> make_on_display(const context_request& r, std::string_view name, const char* driver) {
    const std::string who(name);
    std::string problem;
    EGLDisplay d = open_display(problem);
    if (d == EGL_NO_DISPLAY)
        return make_error(log_code::device_creation_failed, who + ": " + (problem.empty() ? "no display" : problem));
    EGLint major = 0, minor = 0;
    bool initialized = false;
    if (driver) {
        // Mesa's loader reads the driver when the display is initialized: the variables are set
        // for that call only, so the application's own contexts keep theirs.
        // LIBGL_ALWAYS_SOFTWARE keeps the loader off a hardware DRI device.
        const scoped_env software("LIBGL_ALWAYS_SOFTWARE", "1");
        const scoped_env override("MESA_LOADER_DRIVER_OVERRIDE", driver);
        // The Vulkan driver under zink looks for a Wayland display and, with no runtime folder,
        // prints an error for a display nobody asked for: it is given an empty one to look in.
        std::optional<scoped_env> runtime;
        if (!std::getenv("XDG_RUNTIME_DIR")) runtime.emplace("XDG_RUNTIME_DIR", "/nonexistent-pace-runtime");
        initialized = eglInitialize(d, &major, &minor);
    } else {
        initialized = eglInitialize(d, &major, &minor);
    }
    if (!initialized)
        return make_error(log_code::device_creation_failed, who + ": eglInitialize failed: " + egl_error_name(eglGetError()));
    const char* exts = eglQueryString(d, EGL_EXTENSIONS);
    if (!has_extension(exts, "EGL_KHR_surfaceless_context")) {
        eglTerminate(d);
        return make_error(log_code::device_creation_failed, who + ": the display lacks EGL_KHR_surfaceless_context");
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        eglTerminate(d);
        return make_error(log_code::device_creation_failed, who + ": desktop OpenGL is not offered (eglBindAPI)");
    }
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!has_extension(exts, "EGL_KHR_no_config_context")) {
        const EGLint want[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLint n = 0;
        if (!eglChooseConfig(d, want, &config, 1, &n) || n == 0) {
            eglTerminate(d);
            return make_error(log_code::device_creation_failed, who + ": no config renders desktop OpenGL");
        }
    }
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, required_major, EGL_CONTEXT_MINOR_VERSION, required_minor,
                              EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                              EGL_CONTEXT_OPENGL_DEBUG, r.debug ? EGL_TRUE : EGL_FALSE, EGL_NONE};
    EGLContext ctx = eglCreateContext(d, config, EGL_NO_CONTEXT, attribs);
    if (ctx == EGL_NO_CONTEXT) {
        const std::string why = egl_error_name(eglGetError());
        std::string offered = "no context at all";
        if (EGLContext any = eglCreateContext(d, config, EGL_NO_CONTEXT, nullptr); any != EGL_NO_CONTEXT) {
            if (eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, any)) {
                auto get_string = reinterpret_cast<PFNGLGETSTRINGPROC>(eglGetProcAddress("glGetString"));
                if (const GLubyte* s = get_string ? get_string(GL_VERSION) : nullptr)
                    offered = reinterpret_cast<const char*>(s);
                eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            }
            eglDestroyContext(d, any);
        }
        eglTerminate(d);
        return make_error(log_code::device_creation_failed,
                          who + ": OpenGL 4.5 core profile requested (" + why + "); EGL offers " + offered);
    }
    auto c = std::make_unique<egl_context>(d, ctx, name);
    if (!c->make_current()) return make_error(log_code::device_creation_failed, who + ": eglMakeCurrent failed");
    if (driver) {
        // A display this process already had open keeps the driver it was opened on.
        auto get_string = reinterpret_cast<PFNGLGETSTRINGPROC>(eglGetProcAddress("glGetString"));
        const GLubyte* renderer = get_string ? get_string(GL_RENDERER) : nullptr;
        const std::string on = renderer ? reinterpret_cast<const char*>(renderer) : "an unknown renderer";
        if (on.rfind(driver, 0) != 0)
            return make_error(log_code::device_creation_failed,
                              who + ": the EGL display runs on " + on + ", not " + driver +
                                  " (a display already open in this process keeps its driver)");
    }
    return std::unique_ptr<gl_context>(std::move(c));
}

}  // namespace

result<std::unique_ptr<gl_context>> make_egl_context(const context_request& r) { return make_on_display(r, "egl", nullptr); }

result<std::unique_ptr<gl_context>> make_zink_context(const context_request& r) {
    auto c = make_on_display(r, "zink", "zink");
    if (!c) {
        error e = c.err();
        e.message += " (zink is Mesa's GL over Vulkan: zink_dri.so in libgl1-mesa-dri, on a Vulkan driver such as "
                     "mesa-vulkan-drivers' lavapipe)";
        return e;
    }
    return c;
}

}  // namespace pace::gl
