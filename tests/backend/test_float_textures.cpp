// Float texture formats (rgba16f, rgba32f, r32f): uploaded as given and read back exactly by a
// program, on every backend; what a skinned program's bone palette is made of.
#include <glm/gtc/packing.hpp>

#include "backend_fixture.hpp"

namespace pace::test {
namespace {

// The texel under the fragment of a 2x2 texture, fetched (no filtering), as the colour.
const char* fragment = R"(#version 450
#include "pace.glsl"
PACE_TEXTURE(1, 1, 0) uniform sampler2D data;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 frag_color;
void main() { frag_color = texelFetch(data, ivec2(min(v_uv * 2.0, vec2(1.0))), 0); }
)";

const glm::vec4 texels[4] = {{0.25f, 0.5f, 0.75f, 1.0f}, {1.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 1.0f, 0.0f, 1.0f}, {0.2f, 0.4f, 0.6f, 1.0f}};

rgba8 expected(glm::vec4 v) { return to_rgba8(v); }

class float_texture_test : public backend_test {
protected:
    image_rgba8 draw_with(texture_format format, std::span<const std::byte> data) {
        const pipeline_handle p = textured_program("app.fetch", fragment);
        auto t = b->create_texture({.name = "data", .width = 2, .height = 2, .format = format, .pixels = data});
        EXPECT_TRUE(t.ok()) << (t ? "" : t.err().message);
        const parameter_block_handle params =
            kit->constants({}, {{t ? *t : texture_handle{}, {.filter = texture_filter::nearest, .repeat = false}}});
        command_stream s;
        begin(s, {}, {0, 0, 0, 1});
        draw(s, p, params, quad(-1.0f, -1.0f, 1.0f, 1.0f));
        s.end_pass({});
        image_rgba8 img = run(s);
        if (t) (void)b->destroy(*t);
        return img;
    }
};

// uv (0, 0) is the quad's lower left, row 0 of memory: texel (0, 0) at pixel (16, 16).
void expect_quadrants(const image_rgba8& img, const std::array<rgba8, 4>& want) {
    EXPECT_EQ(img.at(16, 16), want[0]);
    EXPECT_EQ(img.at(48, 16), want[1]);
    EXPECT_EQ(img.at(16, 48), want[2]);
    EXPECT_EQ(img.at(48, 48), want[3]);
}

TEST_P(float_texture_test, rgba32f_texels_are_read_as_uploaded) {
    const image_rgba8 img = draw_with(texture_format::rgba32f, std::as_bytes(std::span(texels)));
    expect_quadrants(img, {expected(texels[0]), expected(texels[1]), expected(texels[2]), expected(texels[3])});
}

TEST_P(float_texture_test, rgba16f_texels_are_read_as_uploaded) {
    std::uint16_t halves[16];
    for (int i = 0; i < 16; ++i) halves[i] = glm::packHalf1x16(texels[i / 4][i % 4]);
    const image_rgba8 img = draw_with(texture_format::rgba16f, std::as_bytes(std::span(halves)));
    expect_quadrants(img, {expected(texels[0]), expected(texels[1]), expected(texels[2]), expected(texels[3])});
}

TEST_P(float_texture_test, r32f_texels_are_read_into_red) {
    const float reds[4] = {0.25f, 0.5f, 0.75f, 1.0f};
    const image_rgba8 img = draw_with(texture_format::r32f, std::as_bytes(std::span(reds)));
    // Red from the texel; a one-channel format reads green and blue 0 and alpha 1.
    expect_quadrants(img, {rgba8{64, 0, 0, 255}, rgba8{128, 0, 0, 255}, rgba8{191, 0, 0, 255}, rgba8{255, 0, 0, 255}});
}

TEST_P(float_texture_test, a_float_texture_of_the_wrong_size_or_drawn_into_is_refused) {
    expect_errors = true;
    const std::uint8_t rgba8_texels[16] = {};
    auto t = b->create_texture({.name = "short", .width = 2, .height = 2, .format = texture_format::rgba32f,
                                .pixels = std::as_bytes(std::span(rgba8_texels))});
    ASSERT_FALSE(t.ok());
    EXPECT_NE(t.err().message.find("texture 'short'"), std::string::npos) << t.err().message;
    auto target = b->create_render_target({.name = "float", .width = 8, .height = 8, .color_format = texture_format::rgba32f});
    ASSERT_FALSE(target.ok());
    EXPECT_NE(target.err().message.find("rgba32f"), std::string::npos) << target.err().message;
}

INSTANTIATE_TEST_SUITE_P(backends, float_texture_test, ::testing::ValuesIn(headless_cases()),
                         [](const auto& info) { return info.param.label(); });

}  // namespace
}  // namespace pace::test
