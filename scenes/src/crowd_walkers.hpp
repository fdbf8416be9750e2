/// \file
/// The crowd's own state of its agents beside the instance set's, and the update's step of it:
/// an array per field, so that the step is one loop of vector code (four agents a step on SSE2,
/// value for value what the one-at-a-time reference computes), its rarer work (a turn at the
/// border, a change of clip) flagged per agent for a second, sparse pass.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "pace/base/math.hpp"

namespace pace::pacemark {

/// What an agent's step flagged (walkers::events).
namespace walker_events {
inline constexpr std::uint8_t turned = 1;  ///< turned back at the border: its rotation follows
inline constexpr std::uint8_t fading = 2;  ///< set off or stopped within the fade: its clips follow
}  // namespace walker_events

/// Each agent's velocity (units per step), its walk schedule (steps walking, then standing,
/// `period` in all) and where it is in it now (steps since it set off), and its latest step's events.
struct walkers {
    std::vector<float> vx, vz;
    std::vector<std::uint32_t> walk, period, cycle;
    std::vector<std::uint8_t> events;
    void resize(std::size_t n) {
        vx.resize(n), vz.resize(n), walk.resize(n), period.resize(n), cycle.resize(n), events.resize(n);
    }
};

/// One step of agents [first, last): each schedule moves on (back to 0 at its period); a
/// walking agent moves by its velocity (positions from `from` into `to`, the same memory for a
/// set written in place; standing ones stay), and one past `half` on x or z, moving outwards,
/// has that component of its velocity reflected (flagged turned); with `fade_steps` above 0,
/// an agent within that many steps of setting off or of stopping is flagged fading.
void step_walkers(walkers& w, std::size_t first, std::size_t last, const glm::vec3* from, glm::vec3* to, float half,
                  std::uint32_t fade_steps);
/// The same, one agent at a time: the reference the vector path is tested against.
void step_walkers_scalar(walkers& w, std::size_t first, std::size_t last, const glm::vec3* from, glm::vec3* to,
                         float half, std::uint32_t fade_steps);

}  // namespace pace::pacemark
