/// \file
/// Backends by name, chosen at start-up: make_backend("gl" | "vk" | "null", options). The null
/// backend is always there; a backend library registers itself through register_backend.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "pace/device/backend.hpp"

namespace pace {

/// A backend registered by name: how to make it and whether it needs the main thread.
struct backend_entry {
    std::string name{};  ///< what options pick it by: "gl", "vk", "null"
    std::string description{};  ///< what it is, for --list-backends
    std::function<result<std::unique_ptr<backend>>(const backend_options&)> create;  ///< makes one
    /// Lines describing what works here (contexts, devices); may try to create one.
    std::function<std::vector<std::string>()> probe;
    /// Whether a backend made with these options must be driven from the thread that made it
    /// (a window's events are the main thread's): the render thread refuses such options.
    /// Unset: never.
    std::function<bool(const backend_options&)> needs_main_thread{};
};

/// Adds a backend to the registry (a second of the same name replaces the first).
void register_backend(backend_entry entry);
/// The backends registered, in name order.
std::vector<const backend_entry*> registered_backends();
std::string backend_names();  ///< "null, gl, vk" in registration order

/// False for an unknown name (make_backend reports it).
bool backend_needs_main_thread(std::string_view name, const backend_options& options);

/// Unknown name: error unknown_backend listing the names. Creation failure: the backend's error.
result<std::unique_ptr<backend>> make_backend(std::string_view name, const backend_options& options = {});

}  // namespace pace
