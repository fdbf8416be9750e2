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
    virtual std::string_view name() const = 0;
    virtual void* get_proc(const char* name) const = 0;
    virtual bool make_current() = 0;
    /// For windows: shows the default framebuffer (after the backend blitted into it), polls events.
    virtual void present() {}
    virtual bool is_window() const { return false; }
    virtual bool should_close() const { return false; }
    virtual void* native_window() const { return nullptr; }  // the GLFWwindow*, for windows
    virtual void framebuffer_size(std::uint32_t& w, std::uint32_t& h) const { (void)w, (void)h; }
    /// The backend's default target became width x height: a window Pace owns follows it.
    virtual void resize(std::uint32_t width, std::uint32_t height) { (void)width, (void)height; }
};

/// What the gl backend asks of a context: its kind, size and window.
struct context_request {
    std::uint32_t width = 1280;
    std::uint32_t height = 720;
    bool debug = false;
};

inline constexpr int required_major = 4;
inline constexpr int required_minor = 5;

result<std::unique_ptr<gl_context>> make_osmesa_context(const context_request& r);
result<std::unique_ptr<gl_context>> make_egl_context(const context_request& r);
result<std::unique_ptr<gl_context>> make_glfw_context(const context_request& r);
/// The context current on the calling thread, its entry points from EGL, GLX or OSMesa (whichever
/// has it current), or from `get_proc` when given.
using gl_proc_loader = void* (*)(const char* name);
result<std::unique_ptr<gl_context>> make_current_context(const context_request& r);
result<std::unique_ptr<gl_context>> make_current_context(const context_request& r, gl_proc_loader get_proc);

/// A context kind by name, as backend_options.context spells it.
struct context_kind {
    std::string_view name{};
    std::string_view description{};
    result<std::unique_ptr<gl_context>> (*make)(const context_request&);
};
/// osmesa, egl, glfw: the order --list-backends shows them in.
std::vector<context_kind> context_kinds();

/// "4.5 (Core Profile) Mesa 22.3.6" -> 4, 5; 0, 0 when unparseable.
void parse_gl_version(const char* version, int& major, int& minor);

}  // namespace pace::gl
