#include "scene.hpp"

namespace pace::conformance {

const std::vector<conformance_scene>& all_scenes() {
    static const std::vector<conformance_scene> scenes = [] {
        std::vector<conformance_scene> out;
        add_raster_scenes(out);
        add_renderer_scenes(out);
        add_pass_scenes(out);
        add_crowd_scenes(out);
        add_skinned_scenes(out);
        add_gpu_scenes(out);
        add_pbr_scenes(out);
        return out;
    }();
    return scenes;
}

const conformance_scene* find_scene(std::string_view name) {
    for (const conformance_scene& s : all_scenes())
        if (s.name == name) return &s;
    return nullptr;
}

}  // namespace pace::conformance
