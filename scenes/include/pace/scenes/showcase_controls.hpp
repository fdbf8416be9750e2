/// \file
/// The showcase while it runs: its configuration file is reloaded when it changes on disk (or on
/// R in a window), a failed reload keeping the running configuration; in a window, keys 1 to 6
/// turn passes on and off and Esc quits.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "pace/scenes/showcase.hpp"

namespace pace::pacemark {

class showcase_controls {
public:
    /// `config_path` may be empty (the built-in configuration: nothing to reload).
    showcase_controls(showcase& s, std::string config_path);

    /// Takes keys from this window (a GLFWwindow*) from now on.
    void attach(void* window);
    /// Before each frame: reloads a changed configuration and applies the keys pressed since
    /// the last call. False once Esc was pressed or the window was asked to close.
    bool step();
    /// Loads the configuration file again and applies it; on an error nothing changes.
    status reload();

    /// The pass each number key turns on and off (1 = shadow_map ... 6 = hud); "" for others.
    static std::string_view pass_for_key(int key);
    static std::string legend();

private:
    showcase& showcase_;
    std::string path_;
    std::filesystem::file_time_type seen_{};
    void* window_ = nullptr;
    bool down_[512] = {};  ///< key state at the last step, for presses (not holds)
};

}  // namespace pace::pacemark
