#include <algorithm>
#include <cmath>

#include "scene.hpp"

namespace pace::conformance {

const std::vector<conformance_scene>& all_scenes() {
    static const std::vector<conformance_scene> scenes = [] {
        std::vector<conformance_scene> out;
        add_raster_scenes(out);
        add_renderer_scenes(out);
        return out;
    }();
    return scenes;
}

const conformance_scene* find_scene(std::string_view name) {
    for (const conformance_scene& s : all_scenes())
        if (s.name == name) return &s;
    return nullptr;
}

rgba8 to_rgba8(glm::vec4 c) {
    auto u = [](float v) { return std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
    return {u(c.r), u(c.g), u(c.b), u(c.a)};
}

}  // namespace pace::conformance
