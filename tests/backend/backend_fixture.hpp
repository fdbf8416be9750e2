// The fixture every backend test shares: one test body, run on every (backend, context) that
// is built. A scene is recorded as a plain command stream, so each test controls the exact
// draw order; every test ends by asserting that the backend reported no error at all.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "../support/backend_cases.hpp"
#include "../support/scene_kit.hpp"
#include "pace/device/backend_registry.hpp"
#include "pace/device/pass_constants.hpp"

namespace pace::test {

inline constexpr std::uint32_t size = 64;

class backend_test : public ::testing::TestWithParam<backend_case> {
protected:
    void SetUp() override;
    void TearDown() override;

    // Resources and recording through the shared scene kit (tests/support/scene_kit.hpp); each
    // test owns what it creates until the backend goes. A helper that fails fails the test.
    pipeline_handle pipeline(const std::string& program, bool textured, cull_mode cull = cull_mode::none,
                             bool depth = true, blend_mode blend = blend_mode::opaque);
    parameter_block_handle color(glm::vec4 rgba, std::vector<texture_binding> textures = {});
    buffer_handle quad(float x0, float y0, float x1, float y1, float z = -1.0f) { return kit->quad(x0, y0, x1, y1, z); }
    buffer_handle triangle(glm::vec2 a, glm::vec2 b, glm::vec2 c, float z = -1.0f) { return kit->triangle(a, b, c, z); }
    texture_handle checker(bool mips = false) { return kit->checker(mips); }
    // The application's program `name`: a quad's positions and uvs (its vertex stage passes the
    // uv on as v_uv at location 0) and `fragment_source`, reading one texture; and its pipeline.
    pipeline_handle textured_program(const std::string& name, const char* fragment_source);

    void begin(command_stream& s, render_target_handle target, glm::vec4 clear, std::uint32_t w = size,
               std::uint32_t h = size) {
        kit->begin(s, target, clear, clear_color_bit | clear_depth_bit, w, h);
    }
    void draw(command_stream& s, pipeline_handle p, parameter_block_handle params, buffer_handle vertices,
              std::uint32_t index_count = 6) {
        kit->draw(s, p, params, vertices, index_count);
    }

    image_rgba8 run(const command_stream& s, render_target_handle target = {});

    std::unique_ptr<backend> b;
    std::unique_ptr<scene_kit> kit;
    std::vector<std::string> errors;  // error-level log messages
    bool expect_errors = false;
};

::testing::AssertionResult near(rgba8 actual, rgba8 expected, int tolerance);

}  // namespace pace::test
