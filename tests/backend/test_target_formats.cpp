// Formats and sample counts on every backend: r32ui texels read back as the integers uploaded,
// multisampled targets whose resolved edges hold exactly the coverage shares of their sample
// count, and the refusals where a device lacks a count.
#include <set>

#include "backend_fixture.hpp"

namespace pace::test {
namespace {

// The r32ui texel under the fragment of a 2x2 texture, its four bytes as the colour.
const char* fragment = R"(#version 450
#include "pace.glsl"
PACE_TEXTURE(1, 1, 0) uniform usampler2D data;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 frag_color;
void main() { frag_color = unpackUnorm4x8(texelFetch(data, ivec2(min(v_uv * 2.0, vec2(1.0))), 0).r); }
)";

class target_format_test : public backend_test {
protected:
    // The grey levels of a white triangle with slanted edges on black, drawn into a target of
    // `samples` samples and resolved.
    std::set<int> edge_levels(std::uint32_t samples) {
        const render_target_handle t = kit->target({.name = "msaa", .width = size, .height = size, .samples = samples});
        command_stream s;
        begin(s, t, {0, 0, 0, 1});
        draw(s, pipeline("flat_color", false), color({1, 1, 1, 1}), triangle({-0.9f, -0.8f}, {0.85f, -0.35f}, {-0.2f, 0.9f}), 3);
        s.end_pass({});
        const image_rgba8 img = run(s, t);
        std::set<int> levels;
        for (std::uint32_t y = 0; y < img.height; ++y)
            for (std::uint32_t x = 0; x < img.width; ++x) levels.insert(img.at(x, y).r);
        return levels;
    }
};

TEST_P(target_format_test, r32ui_texels_are_read_as_the_integers_uploaded) {
    const pipeline_handle p = textured_program("app.fetch_uint", fragment);
    const std::uint32_t texels[4] = {0xff302010u, 0x80ff0001u, 0x12345678u, 0xfedcba98u};
    auto t = b->create_texture({.name = "ids", .width = 2, .height = 2, .format = texture_format::r32ui,
                                .pixels = std::as_bytes(std::span(texels))});
    ASSERT_TRUE(t.ok()) << t.err().message;
    const parameter_block_handle params = kit->constants({}, {{*t, {.filter = texture_filter::nearest, .repeat = false}}});
    command_stream s;
    begin(s, {}, {0, 0, 0, 1});
    draw(s, p, params, quad(-1.0f, -1.0f, 1.0f, 1.0f));
    s.end_pass({});
    const image_rgba8 img = run(s);
    auto bytes = [](std::uint32_t v) {
        return rgba8{std::uint8_t(v), std::uint8_t(v >> 8), std::uint8_t(v >> 16), std::uint8_t(v >> 24)};
    };
    EXPECT_EQ(img.at(16, 16), bytes(texels[0]));
    EXPECT_EQ(img.at(48, 16), bytes(texels[1]));
    EXPECT_EQ(img.at(16, 48), bytes(texels[2]));
    EXPECT_EQ(img.at(48, 48), bytes(texels[3]));
    // Integer texels are fetched, never filtered: the validating layer refuses (and counts) a filter.
    expect_errors = true;
    const std::uint64_t errors_before = b->counters().errors;
    auto filtered = b->create_parameter_block({.name = "filtered", .textures = {{*t, {.filter = texture_filter::linear}}}});
    ASSERT_FALSE(filtered.ok());
    EXPECT_NE(filtered.err().message.find("'ids' (r32ui) is sampled with filtering"), std::string::npos);
    EXPECT_EQ(b->counters().errors, errors_before + 1);
}

TEST_P(target_format_test, a_4x_target_resolves_edges_to_quarter_shares) {
    EXPECT_EQ(edge_levels(1), (std::set<int>{0, 255}));
    EXPECT_EQ(edge_levels(4), (std::set<int>{0, 64, 128, 191, 255}));
}

// llvmpipe and lavapipe list sample counts 1 and 4 only: there a 2x target is refused naming the
// count (GL would quietly give 4); a device that lists 2 resolves edges to halves.
TEST_P(target_format_test, a_2x_target_resolves_edges_to_halves_or_is_refused_where_the_device_lacks_it) {
    auto t = b->create_render_target({.name = "msaa2", .width = size, .height = size, .samples = 2});
    if (!t.ok()) {
        EXPECT_NE(t.err().message.find("cannot draw 2 samples a pixel"), std::string::npos) << t.err().message;
        EXPECT_EQ(t.err().code, log_code::unsupported);
        EXPECT_NE(b->device().name.find("llvmpipe"), std::string::npos)
            << "only the software rasterizers are known to lack 2x: " << b->device().name;
        errors.clear();
        return;
    }
    (void)b->destroy(*t);
    EXPECT_EQ(edge_levels(2), (std::set<int>{0, 128, 255}));
}

TEST_P(target_format_test, sample_counts_and_depth_formats_are_checked) {
    expect_errors = true;  // four refusals, counted below
    auto three = b->create_render_target({.name = "three", .width = 8, .height = 8, .samples = 3});
    ASSERT_FALSE(three.ok());
    EXPECT_NE(three.err().message.find("3 samples (1, 2 or 4)"), std::string::npos) << three.err().message;
    auto depth_only = b->create_render_target({.name = "shadow", .width = 8, .height = 8, .has_color = false, .samples = 4});
    ASSERT_FALSE(depth_only.ok());
    EXPECT_NE(depth_only.err().message.find("a multisampled target has colour to resolve"), std::string::npos);
    auto colour_depth = b->create_render_target(
        {.name = "odd", .width = 8, .height = 8, .depth_format = texture_format::rgba8});
    ASSERT_FALSE(colour_depth.ok());
    EXPECT_NE(colour_depth.err().message.find("depth format cannot be rgba8"), std::string::npos);
    auto ms = b->create_render_target({.name = "ms", .width = 8, .height = 8, .samples = 4});
    ASSERT_TRUE(ms.ok()) << ms.err().message;
    EXPECT_TRUE(b->target_texture(*ms).ok());
    auto ms_depth = b->target_depth_texture(*ms);
    ASSERT_FALSE(ms_depth.ok());
    EXPECT_NE(ms_depth.err().message.find("multisampled; its depth is not sampled"), std::string::npos);
    auto d24 = b->create_render_target({.name = "d24", .width = 8, .height = 8, .depth_format = texture_format::depth24_stencil8});
    ASSERT_TRUE(d24.ok()) << d24.err().message;
    EXPECT_TRUE(b->target_depth_texture(*d24).ok());
    EXPECT_EQ(b->counters().errors, 4u);
}

INSTANTIATE_TEST_SUITE_P(backends, target_format_test, ::testing::ValuesIn(headless_cases()),
                         [](const auto& info) { return info.param.label(); });

}  // namespace
}  // namespace pace::test
