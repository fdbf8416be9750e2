#include "pace/scenes/crowd_controls.hpp"

#include <GLFW/glfw3.h>

#include <cstdio>

namespace pace::pacemark {

bool crowd_controls::press(int key) {
    instance_set& agents = crowd_.agents();
    switch (key) {
        case GLFW_KEY_L: agents.lod = !agents.lod; break;
        case GLFW_KEY_F: crowd_.frozen = !crowd_.frozen; break;
        case GLFW_KEY_C: agents.show_levels = !agents.show_levels; break;
        default: return false;
    }
    std::fprintf(stderr, "pacemark: LOD %s, crowd %s, level colours %s\n", agents.lod ? "on" : "off",
                 crowd_.frozen ? "frozen" : "walking", agents.show_levels ? "on" : "off");
    return true;
}

bool crowd_controls::step() {
    if (!window_) return true;
    auto* w = static_cast<GLFWwindow*>(window_);
    glfwPollEvents();
    if (glfwWindowShouldClose(w)) return false;
    for (int key : {GLFW_KEY_ESCAPE, GLFW_KEY_L, GLFW_KEY_F, GLFW_KEY_C}) {
        const bool down = glfwGetKey(w, key) == GLFW_PRESS;
        const bool pressed = down && !down_[key];
        down_[key] = down;
        if (!pressed) continue;
        if (key == GLFW_KEY_ESCAPE) return false;
        press(key);
    }
    return true;
}

}  // namespace pace::pacemark
