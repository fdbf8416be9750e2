/// \file
/// GLFW belongs to the application as much as to Pace: an application may initialise it, make
/// its own windows and set its own error callback before, while and after Pace opens one. Pace
/// initialises GLFW only when nobody has, terminates it only when it initialised it and its last
/// window has closed, and puts the application's error callback back after each of its calls.
#pragma once

#include <string>

#include "pace/base/result.hpp"

namespace pace {

/// Held by each of Pace's windows for as long as it is open.
class glfw_library {
public:
    /// Initialises GLFW if no window holds it yet; the error says why it cannot.
    static result<glfw_library> acquire();
    /// Takes the other's hold on the library.
    glfw_library(glfw_library&& other) noexcept : held_(other.held_) { other.held_ = false; }
    glfw_library& operator=(glfw_library&&) = delete;
    ~glfw_library();

private:
    glfw_library() = default;
    bool held_ = true;
};

/// While one lives, GLFW's errors are caught (last()) instead of reaching the application's
/// callback, which is put back when it goes.
class glfw_errors {
public:
    glfw_errors();
    ~glfw_errors();
    glfw_errors(const glfw_errors&) = delete;
    glfw_errors& operator=(const glfw_errors&) = delete;
    /// The latest error caught on this thread ("description (code)"), empty if none.
    std::string last() const;

private:
    void (*previous_)(int, const char*) = nullptr;
};

}  // namespace pace
