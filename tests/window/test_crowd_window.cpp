// The crowd scene in a real window (under Xvfb in CI), on GL and on Vulkan: it walks, and its
// keys turn LOD off, freeze the crowd and show the levels as colours.
#include <gtest/gtest.h>

#include <GLFW/glfw3.h>

#include "pace/gl/gl_backend.hpp"
#include "pace/scenes/crowd_controls.hpp"
#include "pace/scenes/pacemark_scene.hpp"
#include "pace/vk/vk_backend.hpp"

namespace pace {
namespace {

void walk_and_press_keys(backend& b, void* window) {
    ASSERT_NE(window, nullptr);
    auto s = pacemark::scene::create(b, {.instances = 2000, .width = 320, .height = 180, .crowd_scene = true});
    ASSERT_TRUE(s.ok()) << s.err().message;
    pacemark::crowd& crowd = *(*s)->get_crowd();
    pacemark::crowd_controls keys(crowd);
    keys.attach(window);
    renderer& r = (*s)->renderer();
    std::uint64_t frame = 0;
    auto next = [&] {
        ASSERT_TRUE(keys.step());  // no Esc, the window stays open
        (*s)->set_frame(++frame);
        ASSERT_TRUE(r.render().ok());
    };
    const glm::vec3 start = crowd.agents().positions()[0];
    for (int i = 0; i < 3; ++i) next();
    EXPECT_NE(crowd.agents().positions()[0], start) << "the agents walk";
    EXPECT_GT(r.stats().lod_instances[2], 0u) << "far agents are impostors";

    ASSERT_TRUE(keys.press(GLFW_KEY_L));  // LOD off: every agent at level 0
    next();
    EXPECT_EQ(r.stats().lod_instances[1] + r.stats().lod_instances[2], 0u);
    ASSERT_TRUE(keys.press(GLFW_KEY_L));

    ASSERT_TRUE(keys.press(GLFW_KEY_F));  // frozen: nobody moves
    const glm::vec3 held = crowd.agents().positions()[0];
    next();
    next();
    EXPECT_EQ(crowd.agents().positions()[0], held);
    ASSERT_TRUE(keys.press(GLFW_KEY_C));
    EXPECT_TRUE(crowd.agents().show_levels);
    next();
    EXPECT_FALSE(keys.press(GLFW_KEY_Q)) << "a key the scene does not use";
    ASSERT_TRUE(b.finish().ok());
    EXPECT_EQ(b.counters().errors, 0u);
    EXPECT_EQ(b.counters().warnings, 0u);
}

TEST(crowd_window, walks_in_a_gl_window_and_its_keys_work) {
    auto made = gl::make_gl_backend({.width = 320, .height = 180, .context = "glfw", .validation = true});
    ASSERT_TRUE(made.ok()) << made.err().message;
    walk_and_press_keys(**made, gl::glfw_window(**made));
}

TEST(crowd_window, walks_in_a_vulkan_window_and_its_keys_work) {
    auto made = vk::make_vk_backend({.width = 320, .height = 180, .context = "glfw", .validation = true});
    ASSERT_TRUE(made.ok()) << made.err().message;
    walk_and_press_keys(**made, vk::glfw_window(**made));
}

}  // namespace
}  // namespace pace
