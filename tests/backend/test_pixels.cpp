// Small scenes with exact answers at pixel centres, on every backend. Pixel (x, y) is in memory
// order: row 0 is clip-space y = -1 (the bottom of the picture).
#include <cmath>

#include "backend_fixture.hpp"

namespace pace::test {
namespace {

const glm::vec4 background{0.25f, 0.5f, 0.75f, 1.0f};

// The clip-space position of a pixel centre of the 64x64 target.
glm::vec2 centre_of(int x, int y) { return {(float(x) + 0.5f) / size * 2.0f - 1.0f, (float(y) + 0.5f) / size * 2.0f - 1.0f}; }

TEST_P(backend_test, clear_fills_every_pixel_with_the_clear_colour) {
    command_stream s;
    begin(s, {}, background);
    s.end_pass({});
    const image_rgba8 img = run(s);
    ASSERT_EQ(img.width, size);
    const rgba8 want = to_rgba8(background);
    EXPECT_EQ(want, (rgba8{64, 128, 191, 255}));
    for (std::uint32_t y = 0; y < size; ++y)
        for (std::uint32_t x = 0; x < size; ++x) ASSERT_EQ(img.at(x, y), want) << x << "," << y;
}

TEST_P(backend_test, triangle_covers_its_centroid_and_not_the_background) {
    command_stream s;
    begin(s, {}, background);
    draw(s, pipeline("flat_color", false), color({1, 0, 0, 1}), triangle({-0.5f, -0.5f}, {0.5f, -0.5f}, {0.0f, 0.5f}), 3);
    s.end_pass({});
    const image_rgba8 img = run(s);
    // Centroid (0, -1/6): pixel (32, 26). Near the apex (y = 0.42) the triangle is narrow.
    EXPECT_EQ(img.at(32, 26), (rgba8{255, 0, 0, 255}));
    EXPECT_EQ(img.at(32, 45), (rgba8{255, 0, 0, 255}));
    EXPECT_EQ(img.at(36, 45), to_rgba8(background));  // right of the apex
    EXPECT_EQ(img.at(32, 10), to_rgba8(background));  // below the base (memory row 10: picture bottom)
    EXPECT_EQ(img.at(2, 60), to_rgba8(background));
    // Coverage follows the edges: count the red pixels against the analytic area (1/2 of
    // a 1 x 1 box in clip space = 1/8 of the target, 512 pixels), give or take the edge pixels.
    int red = 0;
    for (std::uint32_t y = 0; y < size; ++y)
        for (std::uint32_t x = 0; x < size; ++x) red += img.at(x, y) == rgba8{255, 0, 0, 255};
    EXPECT_NEAR(red, 512, 20);
}

TEST_P(backend_test, back_faces_are_culled_and_front_faces_kept) {
    const pipeline_handle cull_back = pipeline("flat_color", false, cull_mode::back);
    command_stream s;
    begin(s, {}, background);
    // Counter-clockwise (front) on the left, clockwise (back) on the right.
    draw(s, cull_back, color({0, 1, 0, 1}), triangle({-0.9f, -0.5f}, {-0.1f, -0.5f}, {-0.5f, 0.5f}), 3);
    draw(s, cull_back, color({1, 0, 0, 1}), triangle({0.1f, -0.5f}, {0.5f, 0.5f}, {0.9f, -0.5f}), 3);
    s.end_pass({});
    const image_rgba8 img = run(s);
    EXPECT_EQ(img.at(16, 26), (rgba8{0, 255, 0, 255}));
    EXPECT_EQ(img.at(48, 26), to_rgba8(background));
}

TEST_P(backend_test, depth_test_keeps_the_nearer_surface_in_either_order) {
    const pipeline_handle p = pipeline("flat_color", false);
    const parameter_block_handle red = color({1, 0, 0, 1}), blue = color({0, 0, 1, 1});
    const buffer_handle near_quad = quad(-0.5f, -0.5f, 0.5f, 0.5f, -2.0f);
    const buffer_handle far_quad = quad(-0.8f, -0.8f, 0.8f, 0.8f, -5.0f);
    for (bool near_first : {true, false}) {
        command_stream s;
        begin(s, {}, background);
        if (near_first) draw(s, p, red, near_quad);
        draw(s, p, blue, far_quad);
        if (!near_first) draw(s, p, red, near_quad);
        s.end_pass({});
        const image_rgba8 img = run(s);
        EXPECT_EQ(img.at(32, 32), (rgba8{255, 0, 0, 255})) << "near first: " << near_first;
        EXPECT_EQ(img.at(8, 8), (rgba8{0, 0, 255, 255})) << "near first: " << near_first;
        EXPECT_EQ(img.at(1, 1), to_rgba8(background));
    }
}

TEST_P(backend_test, alpha_blending_mixes_source_over_destination) {
    command_stream s;
    begin(s, {}, {0, 0, 1, 1});
    draw(s, pipeline("flat_color", false, cull_mode::none, false, blend_mode::alpha), color({1, 0, 0, 0.25f}),
         quad(-1, -1, 1, 1));
    s.end_pass({});
    const image_rgba8 img = run(s);
    // rgb = 0.25 * (1,0,0) + 0.75 * (0,0,1); alpha = 0.25 + 0.75 * 1.
    EXPECT_TRUE(near(img.at(20, 40), rgba8{64, 0, 191, 255}, 1));
}

TEST_P(backend_test, nearest_sampling_returns_the_texel_under_the_pixel) {
    command_stream s;
    begin(s, {}, background);
    draw(s, pipeline("textured", true), color({1, 1, 1, 1}, {{checker(), {texture_filter::nearest, false}}}),
         quad(-1, -1, 1, 1));
    s.end_pass({});
    const image_rgba8 img = run(s);
    EXPECT_EQ(img.at(10, 10), (rgba8{255, 0, 0, 255}));    // uv (0.16, 0.16): texel (0, 0)
    EXPECT_EQ(img.at(50, 10), (rgba8{0, 255, 0, 255}));    // texel (1, 0)
    EXPECT_EQ(img.at(10, 50), (rgba8{0, 0, 255, 255}));    // texel (0, 1)
    EXPECT_EQ(img.at(50, 50), (rgba8{255, 255, 255, 255}));
}

TEST_P(backend_test, linear_sampling_blends_neighbouring_texels) {
    command_stream s;
    begin(s, {}, background);
    draw(s, pipeline("textured", true), color({1, 1, 1, 1}, {{checker(), {texture_filter::linear, false}}}),
         quad(-1, -1, 1, 1));
    s.end_pass({});
    const image_rgba8 img = run(s);
    for (auto [x, y] : {std::pair{31, 31}, {20, 40}, {5, 58}, {45, 12}}) {
        const glm::vec2 uv = (centre_of(x, y) + 1.0f) * 0.5f;
        EXPECT_TRUE(near(img.at(x, y), to_rgba8(bilinear_checker(uv)), 2)) << x << "," << y;
    }
}

TEST_P(backend_test, mipmapped_texture_minified_to_one_pixel_is_the_average) {
    // The whole 2x2 texture on a 1x1-pixel quad: the 1x1 mip level, the average of the four.
    command_stream s;
    begin(s, {}, background);
    const float px = 2.0f / size;
    draw(s, pipeline("textured", true), color({1, 1, 1, 1}, {{checker(true), {texture_filter::linear_mipmap, false}}}),
         quad(0, 0, px, px));
    s.end_pass({});
    const image_rgba8 img = run(s);
    EXPECT_TRUE(near(img.at(32, 32), rgba8{128, 128, 128, 255}, 2));
}

TEST_P(backend_test, render_target_drawn_in_one_pass_is_sampled_in_the_next) {
    auto target = b->create_render_target({.name = "test.rt", .width = 32, .height = 32});
    ASSERT_TRUE(target.ok()) << target.err().message;
    auto texture = b->target_texture(*target);
    ASSERT_TRUE(texture.ok());
    command_stream s;
    begin(s, *target, {0, 1, 0, 1}, 32, 32);
    draw(s, pipeline("flat_color", false), color({1, 0, 0, 1}), quad(-1, -1, 0, 1));  // left half red
    s.end_pass({});
    begin(s, {}, background);
    draw(s, pipeline("textured", true), color({1, 1, 1, 1}, {{*texture, {texture_filter::nearest, false}}}),
         quad(-1, -1, 1, 1));
    s.end_pass({});
    const image_rgba8 img = run(s);
    EXPECT_EQ(img.at(10, 32), (rgba8{255, 0, 0, 255}));
    EXPECT_EQ(img.at(54, 32), (rgba8{0, 255, 0, 255}));
    auto rt = b->read_pixels(*target);
    ASSERT_TRUE(rt.ok());
    EXPECT_EQ(rt->width, 32u);
    EXPECT_EQ(rt->at(5, 5), (rgba8{255, 0, 0, 255}));
}

TEST_P(backend_test, srgb_target_stores_linear_colours_encoded) {
    auto target = b->create_render_target({.name = "test.srgb", .width = 16, .height = 16,
                                           .color_format = texture_format::srgb8_alpha8});
    ASSERT_TRUE(target.ok()) << target.err().message;
    command_stream s;
    begin(s, *target, {0.5f, 0.0f, 1.0f, 1.0f}, 16, 16);
    draw(s, pipeline("flat_color", false), color({0.214f, 0.5f, 0.0f, 1.0f}), quad(-1, -1, 0, 1));  // left half
    s.end_pass({});
    const image_rgba8 img = run(s, *target);
    // sRGB encode: 0.5 -> 0.7354 (188), 0.214 -> 0.5 (128); 0 and 1 stay.
    EXPECT_TRUE(near(img.at(12, 8), rgba8{188, 0, 255, 255}, 1));  // cleared
    EXPECT_TRUE(near(img.at(3, 8), rgba8{128, 188, 0, 255}, 1));   // drawn
}

TEST_P(backend_test, viewport_maps_clip_space_to_its_rectangle) {
    command_stream s;
    begin(s, {}, background);
    s.set_viewport({.x = 0, .y = 0, .width = 32, .height = 32});
    draw(s, pipeline("flat_color", false), color({1, 1, 0, 1}), quad(-1, -1, 1, 1));
    s.end_pass({});
    const image_rgba8 img = run(s);
    EXPECT_EQ(img.at(0, 0), (rgba8{255, 255, 0, 255}));
    EXPECT_EQ(img.at(31, 31), (rgba8{255, 255, 0, 255}));
    EXPECT_EQ(img.at(32, 31), to_rgba8(background));
    EXPECT_EQ(img.at(31, 32), to_rgba8(background));
}

TEST_P(backend_test, scissor_clips_drawing_to_its_rectangle) {
    command_stream s;
    begin(s, {}, background);
    s.set_scissor({.enabled = 1, .x = 8, .y = 40, .width = 16, .height = 8});
    draw(s, pipeline("flat_color", false), color({1, 0, 1, 1}), quad(-1, -1, 1, 1));
    s.set_scissor({.enabled = 0});
    s.end_pass({});
    const image_rgba8 img = run(s);
    int magenta = 0;
    for (std::uint32_t y = 0; y < size; ++y)
        for (std::uint32_t x = 0; x < size; ++x) {
            const bool inside = x >= 8 && x < 24 && y >= 40 && y < 48;
            const bool m = img.at(x, y) == rgba8{255, 0, 255, 255};
            magenta += m;
            if (inside != m) ADD_FAILURE() << "pixel " << x << "," << y;
        }
    EXPECT_EQ(magenta, 16 * 8);
}

TEST_P(backend_test, stale_handle_in_a_stream_is_reported_not_dereferenced) {
    expect_errors = true;
    const buffer_handle v = quad(-1, -1, 1, 1);
    ASSERT_TRUE(b->destroy(v).ok());
    command_stream s;
    begin(s, {}, background);
    draw(s, pipeline("flat_color", false), color({1, 1, 1, 1}), v);
    s.end_pass({});
    const status st = b->execute(s);
    ASSERT_FALSE(st.ok());
    EXPECT_EQ(st.err().code, log_code::stale_handle);
    EXPECT_GE(b->counters().errors, 1u);
}

TEST_P(backend_test, missing_program_is_named_with_the_built_in_ones) {
    auto p = b->create_pipeline({.name = "bad", .program = "no_such_program",
                                 .format = vertex_format::interleaved({{vertex_semantic::position, vertex_type::float3}})});
    ASSERT_FALSE(p.ok());
    EXPECT_NE(p.err().message.find("no program 'no_such_program'"), std::string::npos) << p.err().message;
    EXPECT_NE(p.err().message.find("flat_color"), std::string::npos) << p.err().message;
}

// Each backend knows which instance inputs a program reads (GL from the linked program, Vulkan
// from the SPIR-V): a pipeline that leaves one out is refused with its name, not drawn with zeros.
TEST_P(backend_test, a_pipeline_leaving_out_an_instance_input_its_program_reads_is_refused) {
    expect_errors = true;
    auto p = b->create_pipeline({.name = "untinted", .program = "flat_color",
                                 .format = vertex_format::interleaved({{vertex_semantic::position, vertex_type::float3}}),
                                 .instance_inputs = instance_input::transform});
    ASSERT_FALSE(p.ok());
    EXPECT_NE(p.err().message.find("pace_instance_tint"), std::string::npos) << p.err().message;
    EXPECT_NE(p.err().message.find("'untinted'"), std::string::npos) << p.err().message;
}

INSTANTIATE_TEST_SUITE_P(backends, backend_test, ::testing::ValuesIn(headless_cases()),
                         [](const auto& info) { return info.param.label(); });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(backend_test);

// Uploads of one frame that outgrow the staging buffer: the buffer grows while the frame's
// earlier copies from the old one are still unsubmitted, so the old one must live until the
// frame is done (Vulkan). The quad's vertices are uploaded between two large uploads; the image
// shows them, and validation sees no destroyed buffer in the submitted work.
TEST_P(backend_test, uploads_that_outgrow_the_staging_buffer_keep_earlier_copies) {
    const buffer_handle vertices = quad(-1, -1, 1, 1);  // the whole target, replaced below
    const std::size_t big = 900 * 1024;
    auto filler = b->create_buffer({.name = "test.filler", .usage = buffer_usage::static_write_only, .size = 3 * big});
    ASSERT_TRUE(filler.ok()) << filler.err().message;
    const std::vector<std::byte> junk(big, std::byte{0x5a});
    const quad_vertex left[4] = {{{-1, -1, -1}, {0, 0}}, {{0, -1, -1}, {1, 0}}, {{0, 1, -1}, {1, 1}}, {{-1, 1, -1}, {0, 1}}};
    for (int frame = 0; frame < 2; ++frame) {
        command_stream s;
        s.update_buffer({.buffer = *filler, .offset = 0, .data = s.add_data(junk)});
        s.update_buffer({.buffer = vertices, .offset = 0, .data = s.add_data(std::as_bytes(std::span(left)))});
        s.update_buffer({.buffer = *filler, .offset = big, .data = s.add_data(junk)});
        s.update_buffer({.buffer = *filler, .offset = 2 * big, .data = s.add_data(junk)});
        begin(s, {}, background);
        draw(s, pipeline("flat_color", false), color({1, 0, 0, 1}), vertices);
        s.end_pass({});
        const image_rgba8 img = run(s);
        EXPECT_EQ(img.at(10, 32), (rgba8{255, 0, 0, 255})) << "frame " << frame;
        EXPECT_EQ(img.at(54, 32), to_rgba8(background)) << "frame " << frame;
    }
    EXPECT_TRUE(b->destroy(*filler).ok());
}

}  // namespace
}  // namespace pace::test
