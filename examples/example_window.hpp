// The window examples' frame loop, the same whoever made the backend: window.cpp on the
// application's GL context, vulkan_app.cpp on its Vulkan surface. The caller includes GLFW
// first (vulkan_app with GLFW_INCLUDE_VULKAN).
#pragma once

#include <cstdlib>
#include <string>

#include "example_crowd.hpp"

namespace example {

inline constexpr pace::extent2d start_size{1280, 720};  // the window's, when it opens

// The command line: --frames N (0: until the window closes), --resize WxH (at half the frames),
// --out PNG (the last frame).
struct options {
    std::uint64_t frames = 0;
    pace::extent2d resize;
    std::string out;
};

inline bool parse(int argc, char** argv, options& o) {
    for (int i = 1; i < argc; ++i) {
        const std::string flag = argv[i];
        const char* value = i + 1 < argc ? argv[i + 1] : nullptr;
        if (flag == "--help") return false;
        if (!value) return std::fprintf(stderr, "%s: %s needs a value\n", argv[0], flag.c_str()), false;
        ++i;
        if (flag == "--frames") o.frames = std::strtoull(value, nullptr, 10);
        else if (flag == "--resize" && std::sscanf(value, "%ux%u", &o.resize.width, &o.resize.height) == 2) continue;
        else if (flag == "--out") o.out = value;
        else return std::fprintf(stderr, "%s: unknown flag or bad value '%s %s'\n", argv[0], flag.c_str(), value), false;
    }
    return true;
}

// Draws the crowd on `b` in `window` until --frames or the window closes; the frame follows the
// window's framebuffer size. `present` shows a frame where the API does not (GL swaps buffers;
// Vulkan presents in render). Returns the exit code.
inline int run(const char* name, pace::backend& b, GLFWwindow* window, const options& o, void (*present)(GLFWwindow*)) {
    auto fail = [name](const pace::error& e) { return std::fprintf(stderr, "%s: %s\n", name, e.message.c_str()), 1; };
    pace::scene_database db(b);
    pace::renderer r(b, db);
    crowd crowd;
    if (pace::status s = crowd.build(b, db, r, 3000); !s) return fail(s.err());
    for (std::uint64_t f = 0; (o.frames == 0 || f < o.frames) && !glfwWindowShouldClose(window); ++f) {
        if (o.resize.width && f == o.frames / 2) glfwSetWindowSize(window, int(o.resize.width), int(o.resize.height));
        glfwPollEvents();
        int width = 0, height = 0;
        glfwGetFramebufferSize(window, &width, &height);
        const pace::extent2d framebuffer{std::uint32_t(width), std::uint32_t(height)};
        if (framebuffer != r.size() && framebuffer.width && framebuffer.height)
            if (pace::status s = r.resize(framebuffer.width, framebuffer.height); !s) return fail(s.err());
        crowd.update(f, r.size());
        if (pace::status s = r.render(); !s) return fail(s.err());
        if (present) present(window);
    }
    std::printf("%s: %llu frames of %u instances, %u draws, last frame %ux%u\n", name,
                static_cast<unsigned long long>(r.frame_index()), r.stats().visible_instances, r.stats().draws, r.size().width,
                r.size().height);
    if (o.out.empty()) return 0;
    auto image = b.read_pixels({});
    if (!image || !pace::write_png(*image, o.out)) return std::fprintf(stderr, "%s: cannot write %s\n", name, o.out.c_str()), 1;
    return 0;
}

}  // namespace example
