/// \file
/// GL context providers: where a GL 4.5 core context comes from. Pace always renders into its
/// own framebuffers; a provider only makes a context current, resolves entry points and, for a
/// window, shows a finished frame.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "pace/base/result.hpp"

namespace pace::gl {

/// A GL context the gl backend draws in (OSMesa, EGL, GLFW or the application's own).
class gl_context {
public:
    virtual ~gl_context() = default;
    /// The context's kind: "osmesa", "egl", "glfw", "current".
    virtual std::string_view name() const = 0;
    /// The address of GL function `name`, or null.
    virtual void* get_proc(const char* name) const = 0;
    /// Makes the context current on the calling thread; false if it cannot be.
    virtual bool make_current() = 0;
    /// For windows: shows the default framebuffer (after the backend blitted into it), polls events.
    virtual void present() {}
    /// Whether the context draws into a window.
    virtual bool is_window() const { return false; }
    /// Whether the window was asked to close.
    virtual bool should_close() const { return false; }
    /// The GLFWwindow*, for windows; null otherwise.
    virtual void* native_window() const { return nullptr; }  // the GLFWwindow*, for windows
    /// The framebuffer's size in pixels, for windows.
    virtual void framebuffer_size(std::uint32_t& w, std::uint32_t& h) const { (void)w, (void)h; }
    /// The backend's default target became width x height: a window Pace owns follows it.
    virtual void resize(std::uint32_t width, std::uint32_t height) { (void)width, (void)height; }
};

/// What the gl backend asks of a context: its kind, size and window.
struct context_request {
    std::uint32_t width = 1280;  ///< pixels
    std::uint32_t height = 720;  ///< pixels
    bool debug = false;  ///< a debug context: KHR_debug messages are logged
};

inline constexpr int required_major = 4;  ///< The GL version a context must offer: 4.5.
inline constexpr int required_minor = 5;  ///< The GL version a context must offer: 4.5.

/// A headless context on OSMesa (software), drawing into its own framebuffer.
result<std::unique_ptr<gl_context>> make_osmesa_context(const context_request& r);
/// A headless context on EGL (a device or surfaceless platform).
result<std::unique_ptr<gl_context>> make_egl_context(const context_request& r);
/// A headless context on Mesa's zink (GL 4.6 over the Vulkan driver), EGL surfaceless: the
/// loader's variables are set for the display's initialization only, not for the process.
result<std::unique_ptr<gl_context>> make_zink_context(const context_request& r);
/// A context with a window, from GLFW.
result<std::unique_ptr<gl_context>> make_glfw_context(const context_request& r);
/// The context current on the calling thread, its entry points from EGL, GLX or OSMesa (whichever
/// has it current), or from `get_proc` when given.
using gl_proc_loader = void* (*)(const char* name);
/// The context current on the calling thread, its functions found by the platform's loader.
result<std::unique_ptr<gl_context>> make_current_context(const context_request& r);
/// The context current on the calling thread, its functions found through `get_proc`.
result<std::unique_ptr<gl_context>> make_current_context(const context_request& r, gl_proc_loader get_proc);

/// A context kind by name, as backend_options.context spells it.
struct context_kind {
    std::string_view name{};  ///< the kind's name, as options.context takes it
    std::string_view description{};  ///< what it is, for --help
    result<std::unique_ptr<gl_context>> (*make)(const context_request&);  ///< makes one
};
/// osmesa, egl, zink, glfw, current: the order --list-backends shows them in.
std::vector<context_kind> context_kinds();

/// "4.5 (Core Profile) Mesa 22.3.6" -> 4, 5; 0, 0 when unparseable.
void parse_gl_version(const char* version, int& major, int& minor);

}  // namespace pace::gl
