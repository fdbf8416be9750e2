// The OpenGL 4.5 backend (libpace_gl). Registers as "gl"; backend_options::context picks the
// context provider: "osmesa" (default), "egl" (surfaceless) or "glfw" (a window).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "pace/backend_registry.hpp"

namespace pace::gl {

void register_gl_backend();
result<std::unique_ptr<backend>> make_gl_backend(const backend_options& options);
// One line per context provider: whether it works here, and the device it gives.
std::vector<std::string> probe_contexts();
// The GLFWwindow* of a gl backend made with context "glfw" (for the application's input
// callbacks), else null.
void* glfw_window(backend& b);

}  // namespace pace::gl
