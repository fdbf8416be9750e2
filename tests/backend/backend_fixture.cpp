#include "backend_fixture.hpp"

#include <cmath>

namespace pace::test {

void backend_test::SetUp() {
    register_backends();
    set_logger([this](log_level level, log_code, std::string_view message) {
        if (level == log_level::error) errors.emplace_back(message);
    });
    backend_options o{.width = size, .height = size, .context = GetParam().context, .validation = true, .validate = true};
    auto made = make_backend(GetParam().backend, o);
    ASSERT_TRUE(made.ok()) << made.err().message;
    b = std::move(*made);
    kit = std::make_unique<scene_kit>(*b, size, size);
}

void backend_test::TearDown() {
    if (b) {
        EXPECT_TRUE(b->finish().ok());
        if (!expect_errors) {
            EXPECT_EQ(b->counters().errors, 0u) << "the backend reported errors";
            EXPECT_EQ(b->counters().warnings, 0u) << "the backend reported validation warnings";
            for (const std::string& e : errors) ADD_FAILURE() << "logged: " << e;
        }
    }
    kit.reset();
    b.reset();
    set_logger({});
}

pipeline_handle backend_test::pipeline(const std::string& program, bool textured, cull_mode cull, bool depth,
                                       blend_mode blend) {
    const pipeline_handle p = kit->pipeline(program, textured, cull, depth, blend);
    EXPECT_FALSE(kit->failed()) << "pipeline " << program;
    return p;
}

parameter_block_handle backend_test::color(glm::vec4 rgba, std::vector<texture_binding> textures) {
    const parameter_block_handle p = kit->color(rgba, std::move(textures));
    EXPECT_FALSE(kit->failed()) << "parameter block";
    return p;
}

image_rgba8 backend_test::run(const command_stream& s, render_target_handle target) {
    auto img = kit->run(s, target);
    EXPECT_TRUE(img.ok()) << (img.ok() ? "" : img.err().message);
    return img.ok() ? *img : image_rgba8{};
}

pipeline_handle backend_test::textured_program(const std::string& name, const char* fragment_source) {
    static const char* vertex = R"(#version 450
#include "pace.glsl"
layout(location = PACE_POSITION) in vec3 position;
layout(location = PACE_UV) in vec2 uv;
PACE_INSTANCE_TRANSFORM_INPUTS
layout(location = 0) out vec2 v_uv;
void main() {
    v_uv = uv;
    gl_Position = pass.view_projection * vec4(PACE_INSTANCE_POINT(vec4(position, 1.0)), 1.0);
}
)";
    const status made = b->create_program(
        {.name = name, .vertex_source = vertex, .fragment_source = fragment_source, .constants_size = 0, .textures = 1});
    EXPECT_TRUE(made.ok()) << (made ? "" : made.err().message);
    vertex_format f;
    f.attributes = {{vertex_semantic::position, vertex_type::float3, 0, 0}, {vertex_semantic::uv, vertex_type::float2, 12, 0}};
    f.strides[0] = sizeof(quad_vertex);
    return kit->pipeline({.name = name, .program = name, .format = f, .instance_inputs = instance_input::transform,
                          .cull = cull_mode::none});
}

::testing::AssertionResult near(rgba8 a, rgba8 e, int tol) {
    const int d = std::max({std::abs(a.r - e.r), std::abs(a.g - e.g), std::abs(a.b - e.b), std::abs(a.a - e.a)});
    if (d <= tol) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "got (" << int(a.r) << "," << int(a.g) << "," << int(a.b) << "," << int(a.a)
                                         << ") expected (" << int(e.r) << "," << int(e.g) << "," << int(e.b) << ","
                                         << int(e.a) << ") within " << tol;
}

}  // namespace pace::test
