// The headless (backend, context) pairs this build can run, shared by the backend tests, the
// conformance suite and its command-line runner.
#pragma once

#include <string>
#include <vector>

namespace pace::test {

struct backend_case {
    std::string backend;  // "gl", "vk"
    std::string context;  // "osmesa", "egl", "zink"; empty for vk
    std::string label() const { return context.empty() ? backend : backend + "_" + context; }
};

// Every headless case built in: gl_osmesa, gl_egl, gl_zink (GL 4.6 on Mesa's zink over the
// Vulkan driver), vk.
std::vector<backend_case> headless_cases();
// Registers the built-in GPU backends with the registry (idempotent).
void register_backends();

}  // namespace pace::test
