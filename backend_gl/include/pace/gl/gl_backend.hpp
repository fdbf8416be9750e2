/// \file
/// The OpenGL 4.5 backend (libpace_gl). Registers as "gl"; backend_options::context picks the
/// context provider: "osmesa" (default), "egl" (surfaceless), "glfw" (a window Pace opens) or
/// "current" (the application's context, current on the calling thread: each frame is blitted
/// into its default framebuffer, which the application presents).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "pace/device/backend_registry.hpp"

namespace pace::gl {

/// Adds "gl" to the backend registry (linking pace::gl does it at start-up).
void register_gl_backend();
/// A GL 4.5 backend on the context options.context names (osmesa, egl, zink, glfw, current).
result<std::unique_ptr<backend>> make_gl_backend(const backend_options& options);
/// A backend on the application's current context whose entry points come from its own loader
/// (e.g. glfwGetProcAddress, SDL_GL_GetProcAddress): context "current" with any window library.
using gl_proc_loader = void* (*)(const char* name);
/// A GL 4.5 backend on the application's current context, its functions found through `get_proc`.
result<std::unique_ptr<backend>> make_gl_backend_on_current_context(const backend_options& options, gl_proc_loader get_proc);
/// One line per context provider: whether it works here, and the device it gives.
std::vector<std::string> probe_contexts();
/// The GLFWwindow* of a gl backend made with context "glfw" (for the application's input
/// callbacks), else null.
void* glfw_window(backend& b);

}  // namespace pace::gl
