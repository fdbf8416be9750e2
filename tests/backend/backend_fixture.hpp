// The fixture every backend test shares: one test body, run on every (backend, context) that
// is built. A scene is recorded as a plain command stream, so each test controls the exact
// draw order; every test ends by asserting that the backend reported no error at all.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "pace/backend_registry.hpp"
#include "pace/pass_constants.hpp"

namespace pace::test {

struct backend_case {
    std::string backend;
    std::string context;
    std::string label() const { return context.empty() ? backend : backend + "_" + context; }
};

// Every headless case this build can run.
std::vector<backend_case> headless_cases();
void register_backends();

inline constexpr std::uint32_t size = 64;

struct quad_vertex {
    glm::vec3 position;
    glm::vec2 uv;
};

class backend_test : public ::testing::TestWithParam<backend_case> {
protected:
    void SetUp() override;
    void TearDown() override;

    // Resources; each test owns what it creates until the backend goes.
    pipeline_handle pipeline(const std::string& program, bool textured, cull_mode cull = cull_mode::none,
                             bool depth = true, blend_mode blend = blend_mode::opaque);
    parameter_block_handle color(glm::vec4 rgba, std::vector<texture_binding> textures = {});
    // A quad from (x0, y0) to (x1, y1) at depth z (world units; the camera maps x, y in [-1, 1]
    // to the whole target and z in [0, -10] to depth [0, 1]); uv (0,0) at (x0, y0).
    buffer_handle quad(float x0, float y0, float x1, float y1, float z = -1.0f);
    buffer_handle triangle(glm::vec2 a, glm::vec2 b, glm::vec2 c, float z = -1.0f);
    buffer_handle indices();  // 0 1 2, 0 2 3

    // Recording helpers.
    void begin(command_stream& s, render_target_handle target, glm::vec4 clear, std::uint32_t w = size,
               std::uint32_t h = size);
    void draw(command_stream& s, pipeline_handle p, parameter_block_handle params, buffer_handle vertices,
              std::uint32_t index_count = 6);

    image_rgba8 run(const command_stream& s, render_target_handle target = {});

    std::unique_ptr<backend> b;
    buffer_handle identity_instance;
    buffer_handle index_buffer;
    std::vector<std::string> errors;  // error-level log messages
    bool expect_errors = false;
};

::testing::AssertionResult near(rgba8 actual, rgba8 expected, int tolerance);
// A colour as an RGBA8 target stores it (round to nearest).
rgba8 to_rgba8(glm::vec4 c);

}  // namespace pace::test
