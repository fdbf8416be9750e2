// Hand-written GL drawing the Pacemark frame with no Pace in between, as the yardsticks for
// the renderer: `ideal` (cull on the CPU, upload the visible transforms once, one instanced draw
// per face colour) and `naive` (one draw per visible instance and face, a uniform per draw, the
// program bound once). They use the same context providers and entry-point loader as the GL
// backend, and the same camera and culling test as the scene, so all three draw the same image.
#pragma once

#include <memory>
#include <string>

#include "pace/image.hpp"
#include "pace/result.hpp"

namespace pace::baselines {

enum class gl_mode { ideal, naive };

struct gl_baseline_config {
    std::uint32_t instances = 8000;
    std::uint32_t width = 1280;
    std::uint32_t height = 720;
    std::string context = "osmesa";
};

class gl_baseline {
public:
    static result<std::unique_ptr<gl_baseline>> create(gl_mode mode, const gl_baseline_config& config);
    virtual ~gl_baseline() = default;

    // Draws frame `frame` and waits until it is finished.
    virtual status render(std::uint64_t frame) = 0;
    virtual result<image_rgba8> read_pixels() = 0;
    virtual std::uint32_t visible_instances() const = 0;
    virtual std::uint32_t draw_calls() const = 0;
    virtual std::uint64_t gl_errors() const = 0;
};

}  // namespace pace::baselines
