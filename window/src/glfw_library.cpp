#include "pace/window/glfw_library.hpp"

#include <GLFW/glfw3.h>

#include <cstdlib>
#include <mutex>

namespace pace {

namespace {

thread_local std::string last_error;
thread_local bool not_initialized = false;

void catch_error(int code, const char* description) {
    if (code == GLFW_NOT_INITIALIZED) not_initialized = true;
    last_error = std::string(description ? description : "unknown") + " (" + std::to_string(code) + ")";
}

std::mutex users_mutex;
int users = 0;               // Pace's open windows
bool initialised_by_pace = false;

}  // namespace

glfw_errors::glfw_errors() : previous_(glfwSetErrorCallback(catch_error)) { last_error.clear(); }
glfw_errors::~glfw_errors() { glfwSetErrorCallback(previous_); }
std::string glfw_errors::last() const { return last_error; }

result<glfw_library> glfw_library::acquire() {
    std::lock_guard lock(users_mutex);
    if (users == 0) {
        glfw_errors errors;
        // GLFW says whether it is initialised only by complaining: a call that needs it reports
        // GLFW_NOT_INITIALIZED when nobody has.
        not_initialized = false;
        (void)glfwGetTime();
        if (not_initialized) {
            if (!glfwInit()) {
                const char* display = std::getenv("DISPLAY");
                const char* wayland = std::getenv("WAYLAND_DISPLAY");
                const std::string why =
                    (!display || !*display) && (!wayland || !*wayland) ? "no display (DISPLAY is not set)" : errors.last();
                return make_error(log_code::device_creation_failed, "cannot open a window: " + why);
            }
            initialised_by_pace = true;
        }
    }
    ++users;
    return glfw_library();
}

glfw_library::~glfw_library() {
    if (!held_) return;
    std::lock_guard lock(users_mutex);
    if (--users == 0 && initialised_by_pace) {
        glfwTerminate();
        initialised_by_pace = false;
    }
}

}  // namespace pace
