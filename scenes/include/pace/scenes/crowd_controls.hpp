/// \file
/// The crowd scene in a window: L turns LOD on and off, F freezes the crowd, C shows each
/// agent's LOD level as its colour, Esc quits. Without a window it does nothing.
#pragma once

#include "pace/scenes/crowd.hpp"

namespace pace::pacemark {

class crowd_controls {
public:
    explicit crowd_controls(crowd& c) : crowd_(c) {}
    /// Takes keys from this window (a GLFWwindow*, or null) from now on.
    void attach(void* window) { window_ = window; }
    /// Before each frame: applies the keys pressed since the last call. False once Esc was
    /// pressed or the window was asked to close.
    bool step();
    /// What a key press does (also what step() calls); false for a key it does not use.
    bool press(int key);

private:
    crowd& crowd_;
    void* window_ = nullptr;
    bool down_[512] = {};
};

}  // namespace pace::pacemark
