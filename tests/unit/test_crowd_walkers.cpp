// The crowd's step of its agents: the four-at-a-time path against the one-at-a-time reference
// (every position, velocity, schedule and event the same bits, in place and written whole,
// over counts that leave tails), and what one agent's step means.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "crowd_walkers.hpp"

namespace pace::pacemark {
namespace {

walkers random_walkers(std::size_t n, std::vector<glm::vec3>& positions, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> at(-10.5f, 10.5f), v(-0.06f, 0.06f);
    walkers w;
    w.resize(n);
    positions.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        positions[i] = {at(rng), 0.01f * float(i % 7), at(rng)};
        w.vx[i] = v(rng), w.vz[i] = v(rng);
        w.walk[i] = 20 + rng() % 40;
        w.period[i] = w.walk[i] + 5 + rng() % 20;
        w.cycle[i] = rng() % w.period[i];
    }
    return w;
}

void expect_same(const walkers& a, const walkers& b, const std::vector<glm::vec3>& pa, const std::vector<glm::vec3>& pb) {
    ASSERT_EQ(std::memcmp(pa.data(), pb.data(), pa.size() * sizeof(glm::vec3)), 0);
    ASSERT_EQ(std::memcmp(a.vx.data(), b.vx.data(), a.vx.size() * 4), 0);
    ASSERT_EQ(std::memcmp(a.vz.data(), b.vz.data(), a.vz.size() * 4), 0);
    ASSERT_EQ(a.cycle, b.cycle);
    ASSERT_EQ(a.events, b.events);
}

TEST(crowd_walkers, four_at_a_time_steps_as_one_at_a_time_does) {
    for (const std::size_t n : {1u, 3u, 4u, 9u, 1003u}) {
        for (const std::uint32_t fade : {0u, 8u}) {
            std::vector<glm::vec3> p, p_ref;
            walkers w = random_walkers(n, p, 11), w_ref = random_walkers(n, p_ref, 11);
            std::size_t turns = 0, fades = 0;
            for (int step = 0; step < 60; ++step) {
                step_walkers(w, 0, n, p.data(), p.data(), 10.0f, fade);  // in place
                step_walkers_scalar(w_ref, 0, n, p_ref.data(), p_ref.data(), 10.0f, fade);
                expect_same(w, w_ref, p, p_ref);
                for (std::uint8_t e : w.events) turns += (e & walker_events::turned) != 0, fades += (e & walker_events::fading) != 0;
                // Written whole, from one array into another: the same again.
                std::vector<glm::vec3> to(n), to_ref(n);
                walkers copy = w, copy_ref = w_ref;
                step_walkers(copy, 0, n, p.data(), to.data(), 10.0f, fade);
                step_walkers_scalar(copy_ref, 0, n, p_ref.data(), to_ref.data(), 10.0f, fade);
                expect_same(copy, copy_ref, to, to_ref);
            }
            if (n == 1003) {
                EXPECT_GT(turns, 20u);  // the border is met, and the schedule's changes
                EXPECT_EQ(fades > 0, fade > 0);
            }
        }
    }
}

TEST(crowd_walkers, an_agent_walks_stands_and_turns_back_at_the_border) {
    walkers w;
    w.resize(1);
    w.vx[0] = 0.5f, w.vz[0] = -0.25f, w.walk[0] = 3, w.period[0] = 5, w.cycle[0] = 0;
    std::vector<glm::vec3> p = {{9.8f, 1.0f, 0.0f}};
    step_walkers(w, 0, 1, p.data(), p.data(), 10.0f, 2);  // cycle 1: walks past 10, turns
    EXPECT_FLOAT_EQ(p[0].x, 10.3f);
    EXPECT_FLOAT_EQ(p[0].z, -0.25f);
    EXPECT_FLOAT_EQ(p[0].y, 1.0f);
    EXPECT_FLOAT_EQ(w.vx[0], -0.5f);
    EXPECT_FLOAT_EQ(w.vz[0], -0.25f);
    EXPECT_EQ(w.events[0], walker_events::turned | walker_events::fading);  // 1 step after setting off
    step_walkers(w, 0, 1, p.data(), p.data(), 10.0f, 2);  // cycle 2: walks back, no event
    EXPECT_FLOAT_EQ(p[0].x, 9.8f);
    EXPECT_EQ(w.events[0], 0);
    step_walkers(w, 0, 1, p.data(), p.data(), 10.0f, 2);  // cycle 3: stands (stopped: fading)
    EXPECT_FLOAT_EQ(p[0].x, 9.8f);
    EXPECT_EQ(w.cycle[0], 3u);
    EXPECT_EQ(w.events[0], walker_events::fading);
    step_walkers(w, 0, 1, p.data(), p.data(), 10.0f, 2);  // cycle 4: stands
    step_walkers(w, 0, 1, p.data(), p.data(), 10.0f, 2);  // back to 0: walks
    EXPECT_EQ(w.cycle[0], 0u);
    EXPECT_FLOAT_EQ(p[0].x, 9.3f);
}

}  // namespace
}  // namespace pace::pacemark
