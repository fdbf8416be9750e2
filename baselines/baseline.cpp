#include "baseline.hpp"

#include <cmath>

#include "pace/scenes/pacemark_scene.hpp"

namespace pace::baselines {

std::string_view to_string(mode m) { return m == mode::ideal ? "ideal" : "naive"; }

result<std::unique_ptr<baseline>> make_baseline(std::string_view backend, mode m, const config& c) {
    if (backend == "gl") return make_gl_baseline(m, c);
    if (backend == "vk") return make_vk_baseline(m, c);
    return make_error(log_code::invalid_argument,
                      "no hand-written " + std::string(to_string(m)) + " baseline for backend '" + std::string(backend) +
                          "'; baselines exist for gl and vk");
}

crowd::crowd(std::uint32_t instances, std::uint32_t width, std::uint32_t height)
    : side_(pacemark::grid_side(instances)), aspect_(float(width) / float(height)) {
    centres_.reserve(instances);
    for (std::uint32_t i = 0; i < instances; ++i) centres_.push_back(pacemark::cell_center(i, side_));
    visible_.reserve(instances);
}

const std::vector<glm::mat4>& crowd::cull(std::uint64_t frame) {
    camera cam;
    cam.look_at(glm::vec3(0.0f), pacemark::view_direction(frame));
    cam.set_perspective(glm::radians(60.0f), aspect_, 0.1f, 4.0f * float(side_));
    view_projection_ = cam.view_projection();
    const frustum f = cam.get_frustum();
    const float radius = std::sqrt(3.0f) / 2.0f;
    visible_.clear();
    for (const glm::vec3& c : centres_)
        if (f.intersects({c, radius})) visible_.push_back(glm::translate(glm::mat4(1.0f), c));
    return visible_;
}

}  // namespace pace::baselines
