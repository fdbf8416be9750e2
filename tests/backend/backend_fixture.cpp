#include "backend_fixture.hpp"

#include <cmath>

#ifdef PACE_HAVE_GL
#include "pace/gl/gl_backend.hpp"
#endif
#ifdef PACE_HAVE_VK
#include "pace/vk/vk_backend.hpp"
#endif

namespace pace::test {

void register_backends() {
#ifdef PACE_HAVE_GL
    gl::register_gl_backend();
#endif
#ifdef PACE_HAVE_VK
    vk::register_vk_backend();
#endif
}

std::vector<backend_case> headless_cases() {
    std::vector<backend_case> cases;
#ifdef PACE_HAVE_GL
    cases.push_back({"gl", "osmesa"});
    cases.push_back({"gl", "egl"});
#endif
#ifdef PACE_HAVE_VK
    cases.push_back({"vk", ""});
#endif
    return cases;
}

void backend_test::SetUp() {
    register_backends();
    set_logger([this](log_level level, log_code, std::string_view message) {
        if (level == log_level::error) errors.emplace_back(message);
    });
    backend_options o{.width = size, .height = size, .context = GetParam().context, .validation = true};
    auto made = make_backend(GetParam().backend, o);
    ASSERT_TRUE(made.ok()) << made.err().message;
    b = std::move(*made);
    const glm::mat4 identity(1.0f);
    identity_instance = *b->create_buffer({.name = "test.instance", .kind = buffer_kind::instance,
                                           .usage = buffer_usage::static_write_only,
                                           .initial_data = std::as_bytes(std::span(&identity, 1))});
    index_buffer = indices();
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
    b.reset();
    set_logger({});
}

pipeline_handle backend_test::pipeline(const std::string& program, bool textured, cull_mode cull, bool depth,
                                       blend_mode blend) {
    vertex_format f;
    f.attributes.push_back({vertex_semantic::position, vertex_type::float3, 0, 0});
    if (textured) f.attributes.push_back({vertex_semantic::uv, vertex_type::float2, 12, 0});
    f.strides[0] = sizeof(quad_vertex);
    auto p = b->create_pipeline({.name = "test." + program, .program = program, .format = f, .cull = cull,
                                 .depth_test = depth, .depth_write = depth, .blend = blend});
    EXPECT_TRUE(p.ok()) << p.err().message;
    return p.ok() ? *p : pipeline_handle{};
}

parameter_block_handle backend_test::color(glm::vec4 rgba, std::vector<texture_binding> textures) {
    parameter_block_desc d{.name = "test.color"};
    d.set_constants(rgba);
    d.textures = std::move(textures);
    auto p = b->create_parameter_block(d);
    EXPECT_TRUE(p.ok()) << p.err().message;
    return p.ok() ? *p : parameter_block_handle{};
}

buffer_handle backend_test::quad(float x0, float y0, float x1, float y1, float z) {
    const quad_vertex v[4] = {{{x0, y0, z}, {0, 0}}, {{x1, y0, z}, {1, 0}}, {{x1, y1, z}, {1, 1}}, {{x0, y1, z}, {0, 1}}};
    return *b->create_buffer({.name = "test.quad", .initial_data = std::as_bytes(std::span(v))});
}

buffer_handle backend_test::triangle(glm::vec2 a, glm::vec2 bb, glm::vec2 c, float z) {
    const quad_vertex v[4] = {{{a, z}, {0, 0}}, {{bb, z}, {1, 0}}, {{c, z}, {1, 1}}, {{c, z}, {1, 1}}};
    return *b->create_buffer({.name = "test.triangle", .initial_data = std::as_bytes(std::span(v))});
}

buffer_handle backend_test::indices() {
    const std::uint32_t i[6] = {0, 1, 2, 0, 2, 3};
    return *b->create_buffer({.name = "test.indices", .kind = buffer_kind::index, .initial_data = std::as_bytes(std::span(i))});
}

void backend_test::begin(command_stream& s, render_target_handle target, glm::vec4 clear, std::uint32_t w,
                         std::uint32_t h) {
    s.begin_pass({.target = target, .clear_flags = clear_color_bit | clear_depth_bit, .clear_color = clear,
                  .clear_depth = 1.0f, .label = s.add_text("test pass")});
    s.set_viewport({.x = 0, .y = 0, .width = std::int32_t(w), .height = std::int32_t(h)});
    pass_constants pc;
    pc.view_projection = pc.projection = glm::ortho(-1.0f, 1.0f, -1.0f, 1.0f, 0.0f, 10.0f);
    pc.viewport = {0, 0, w, h};
    s.set_pass_constants({.data = s.add_data(std::as_bytes(std::span(&pc, 1)))});
}

void backend_test::draw(command_stream& s, pipeline_handle p, parameter_block_handle params, buffer_handle vertices,
                        std::uint32_t index_count) {
    s.bind_pipeline({.pipeline = p});
    s.bind_parameters({.parameters = params});
    s.bind_vertex_buffer({.stream = 0, .buffer = vertices});
    s.bind_index_buffer({.buffer = index_buffer, .format = std::uint32_t(index_type::u32)});
    s.bind_instances({.buffer = identity_instance});
    s.draw_indexed({.index_count = index_count, .instance_count = 1});
}

image_rgba8 backend_test::run(const command_stream& s, render_target_handle target) {
    const status st = b->execute(s);
    EXPECT_TRUE(st.ok()) << (st.ok() ? "" : st.err().message);
    auto img = b->read_pixels(target);
    EXPECT_TRUE(img.ok()) << (img.ok() ? "" : img.err().message);
    return img.ok() ? *img : image_rgba8{};
}

rgba8 to_rgba8(glm::vec4 c) {
    auto u = [](float v) { return std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
    return {u(c.r), u(c.g), u(c.b), u(c.a)};
}

::testing::AssertionResult near(rgba8 a, rgba8 e, int tol) {
    const int d = std::max({std::abs(a.r - e.r), std::abs(a.g - e.g), std::abs(a.b - e.b), std::abs(a.a - e.a)});
    if (d <= tol) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "got (" << int(a.r) << "," << int(a.g) << "," << int(a.b) << "," << int(a.a)
                                         << ") expected (" << int(e.r) << "," << int(e.g) << "," << int(e.b) << ","
                                         << int(e.a) << ") within " << tol;
}

}  // namespace pace::test
