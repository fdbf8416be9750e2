// Hand-written drawing of the Pacemark frame straight on the graphics API, no Pace in between:
// the yardsticks the renderer is measured against (pacemark --mode, --compare).
//   ideal  the minimum for the frame: cull on the CPU, upload the visible transforms once, one
//          instanced draw per face colour;
//   naive  what a user writes without a submission engine: one draw per visible instance and
//          face, the transform set per draw (a GL uniform, a Vulkan push constant), the program
//          bound once.
// Both use the scene's camera and culling test (crowd below), so they draw the renderer's image.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "pace/frame/camera.hpp"
#include "pace/base/image.hpp"
#include "pace/base/result.hpp"

namespace pace::baselines {

enum class mode { ideal, naive };
std::string_view to_string(mode m);

struct config {
    std::uint32_t instances = 8000;
    std::uint32_t width = 1280;
    std::uint32_t height = 720;
    std::string context;      // gl: osmesa (default) or egl
    std::string device;       // vk: index or name, as for the vk backend
    bool validation = false;  // vk: VK_LAYER_KHRONOS_validation; gl: KHR_debug is always on
};

class baseline {
public:
    virtual ~baseline() = default;

    // Draws frame `frame` and waits until the device has finished it.
    virtual status render(std::uint64_t frame) = 0;
    virtual result<image_rgba8> read_pixels() = 0;
    virtual std::uint32_t visible_instances() const = 0;
    virtual std::uint32_t draw_calls() const = 0;
    // GL debug-output errors, or Vulkan validation errors, since creation.
    virtual std::uint64_t api_errors() const = 0;
};

// backend "gl" or "vk"; another name is an invalid_argument error naming it.
result<std::unique_ptr<baseline>> make_baseline(std::string_view backend, mode m, const config& c);
result<std::unique_ptr<baseline>> make_gl_baseline(mode m, const config& c);
result<std::unique_ptr<baseline>> make_vk_baseline(mode m, const config& c);

// The Pacemark crowd as the baselines see it: the grid's centres, and per frame the camera and
// the translations of the instances it sees, in grid order (the renderer's cull test).
class crowd {
public:
    crowd(std::uint32_t instances, std::uint32_t width, std::uint32_t height);
    // Points the camera for `frame` and culls; returns the visible instances' model matrices.
    const std::vector<glm::mat4>& cull(std::uint64_t frame);
    const glm::mat4& view_projection() const { return view_projection_; }

private:
    std::uint32_t side_;
    float aspect_;
    std::vector<glm::vec3> centres_;
    std::vector<glm::mat4> visible_;
    glm::mat4 view_projection_{1.0f};
};

}  // namespace pace::baselines
