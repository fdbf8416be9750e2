#include "pace/scenes/showcase_controls.hpp"

#include <GLFW/glfw3.h>

#include <array>
#include <cstdio>
#include <system_error>

#include "pace/config/renderer_config.hpp"

namespace pace::pacemark {

namespace {

constexpr std::array<std::string_view, 6> key_passes = {"shadow_map", "sky", "world", "debug_bounds", "post", "hud"};

std::filesystem::file_time_type mtime(const std::string& path) {
    std::error_code ec;
    const auto t = std::filesystem::last_write_time(path, ec);
    return ec ? std::filesystem::file_time_type{} : t;
}

}  // namespace

showcase_controls::showcase_controls(showcase& s, std::string config_path) : showcase_(s), path_(std::move(config_path)) {
    if (!path_.empty()) seen_ = mtime(path_);
}

void showcase_controls::attach(void* window) {
    window_ = window;
    if (window_) showcase_.set_hud_note(legend());
}

std::string_view showcase_controls::pass_for_key(int key) {
    return key >= GLFW_KEY_1 && key < GLFW_KEY_1 + int(key_passes.size()) ? key_passes[std::size_t(key - GLFW_KEY_1)] : "";
}

std::string showcase_controls::legend() {
    std::string out = "keys:";
    for (std::size_t i = 0; i < key_passes.size(); ++i) out.append(" ").append(std::to_string(i + 1)).append(" ").append(key_passes[i]);
    return out.append("\nR reload   Esc quit");
}

status showcase_controls::reload() {
    if (path_.empty()) return make_error(log_code::invalid_argument, "no --config file to reload");
    auto cfg = config::load_renderer_config(path_);
    status st = cfg ? showcase_.apply(*cfg) : status(cfg.err());
    const std::string note = st ? std::string("reloaded ").append(path_)
                                : std::string(st.err().message).append("\n(the running configuration stays)");
    std::fprintf(stderr, "pacemark: %s\n", note.c_str());
    showcase_.set_hud_note(window_ ? legend().append("\n").append(note) : note);
    return st;
}

bool showcase_controls::step() {
    if (!path_.empty()) {
        const auto now = mtime(path_);
        if (now != seen_) {
            seen_ = now;
            (void)reload();
        }
    }
    if (!window_) return true;
    auto* w = static_cast<GLFWwindow*>(window_);
    glfwPollEvents();
    if (glfwWindowShouldClose(w)) return false;
    auto pressed = [&](int key) {
        const bool down = glfwGetKey(w, key) == GLFW_PRESS;
        const bool was = down_[key];
        down_[key] = down;
        return down && !was;
    };
    if (pressed(GLFW_KEY_ESCAPE)) return false;
    if (pressed(GLFW_KEY_R)) (void)reload();
    for (int k = GLFW_KEY_1; k < GLFW_KEY_1 + int(key_passes.size()); ++k)
        if (pressed(k)) showcase_.toggle(pass_for_key(k));
    return true;
}

}  // namespace pace::pacemark
