// Scenes recorded as plain command streams: each controls its exact draw order, so each tests one
// rule of rasterization, depth, blending, sampling or targets. Pixel (x, y) is in memory order:
// row 0 is clip-space y = -1, the bottom of the picture.
#include <cmath>
#include <cstring>

#include "scene.hpp"

namespace pace::conformance {

namespace {

const glm::vec4 background{0.25f, 0.5f, 0.75f, 1.0f};
const rgba8 bg = {64, 128, 191, 255};
const rgba8 red = {255, 0, 0, 255}, green = {0, 255, 0, 255}, blue = {0, 0, 255, 255}, white = {255, 255, 255, 255};
const rgba8 yellow = {255, 255, 0, 255}, magenta = {255, 0, 255, 255};

// A 64x64 scene's clip-space position of a pixel centre.
glm::vec2 centre_of(int x, int y, int size = 64) {
    return {(float(x) + 0.5f) / float(size) * 2.0f - 1.0f, (float(y) + 0.5f) / float(size) * 2.0f - 1.0f};
}

result<image_rgba8> draw_depth(scene_kit& k, bool near_first) {
    const pipeline_handle p = k.pipeline("flat_color", false);
    const parameter_block_handle r = k.color({1, 0, 0, 1}), b = k.color({0, 0, 1, 1});
    const buffer_handle near_quad = k.quad(-0.5f, -0.5f, 0.5f, 0.5f, -2.0f);
    const buffer_handle far_quad = k.quad(-0.8f, -0.8f, 0.8f, 0.8f, -5.0f);
    command_stream s;
    k.begin(s, {}, background);
    if (near_first) k.draw(s, p, r, near_quad);
    k.draw(s, p, b, far_quad);
    if (!near_first) k.draw(s, p, r, near_quad);
    s.end_pass({});
    return k.run(s);
}

// Square quads of 32, 16, 8, 4, 2 and 1 pixels along one row, textured with a 16x16 red/green
// checker of 2x2-texel blocks: from 4 pixels down, every mip level sampled is the average.
result<image_rgba8> draw_mipmaps(scene_kit& k) {
    std::vector<std::uint8_t> texels;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const bool g = ((x / 2) + (y / 2)) % 2;
            texels.insert(texels.end(), {std::uint8_t(g ? 0 : 255), std::uint8_t(g ? 255 : 0), 0, 255});
        }
    const texture_handle t = k.texture(16, 16, texels, true);
    const pipeline_handle p = k.pipeline("textured", true);
    const parameter_block_handle params = k.color({1, 1, 1, 1}, {{t, {texture_filter::linear_mipmap, true}}});
    command_stream s;
    k.begin(s, {}, background);
    int x = 0;
    for (int size : {32, 16, 8, 4, 2, 1}) {
        const float x0 = float(x) / 32.0f - 1.0f, y0 = 16.0f / 32.0f - 1.0f;
        k.draw(s, p, params, k.quad(x0, y0, x0 + float(size) / 32.0f, y0 + float(size) / 32.0f));
        x += size;
    }
    s.end_pass({});
    return k.run(s);
}

// Four quadrants, each the checker through a different vertex and index layout.
result<image_rgba8> draw_vertex_formats(scene_kit& k) {
    vertex_format interleaved;
    interleaved.attributes = {{vertex_semantic::position, vertex_type::float3, 0, 0},
                              {vertex_semantic::uv, vertex_type::float2, 12, 0}};
    interleaved.strides[0] = sizeof(quad_vertex);
    vertex_format separate;
    separate.attributes = {{vertex_semantic::position, vertex_type::float3, 0, 0},
                           {vertex_semantic::uv, vertex_type::float2, 0, 1}};
    separate.strides[0] = 12;
    separate.strides[1] = 8;
    const pipeline_handle p_interleaved = k.pipeline({.name = "conformance.interleaved", .program = "textured",
                                                      .format = interleaved, .cull = cull_mode::back});
    const pipeline_handle p_separate = k.pipeline({.name = "conformance.separate", .program = "textured",
                                                   .format = separate, .cull = cull_mode::back});
    const parameter_block_handle params = k.color({1, 1, 1, 1}, {{k.checker(), {texture_filter::nearest, false}}});
    const std::uint16_t i16[6] = {0, 1, 2, 0, 2, 3};
    const buffer_handle indices16 = k.buffer(buffer_kind::index, std::as_bytes(std::span(i16)), "conformance.u16");
    const buffer_handle indices32 = k.quad_indices();

    command_stream s;
    k.begin(s, {}, background);
    for (int q = 0; q < 4; ++q) {
        const float x0 = (q % 2) ? 0.0f : -1.0f, y0 = (q / 2) ? 0.0f : -1.0f;
        const glm::vec3 pos[4] = {{x0, y0, -1}, {x0 + 1, y0, -1}, {x0 + 1, y0 + 1, -1}, {x0, y0 + 1, -1}};
        const glm::vec2 uv[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        const bool u16 = q % 2 == 1;
        if (q < 2) {  // one interleaved stream
            quad_vertex v[4];
            for (int i = 0; i < 4; ++i) v[i] = {pos[i], uv[i]};
            s.bind_pipeline({.pipeline = p_interleaved});
            s.bind_vertex_buffer({.stream = 0, .buffer = k.buffer(buffer_kind::vertex, std::as_bytes(std::span(v)), "interleaved")});
        } else if (q == 2) {  // two streams in two buffers
            s.bind_pipeline({.pipeline = p_separate});
            s.bind_vertex_buffer({.stream = 0, .buffer = k.buffer(buffer_kind::vertex, std::as_bytes(std::span(pos)), "positions")});
            s.bind_vertex_buffer({.stream = 1, .buffer = k.buffer(buffer_kind::vertex, std::as_bytes(std::span(uv)), "uvs")});
        } else {  // two streams at two offsets of one buffer
            std::vector<std::byte> both(sizeof pos + sizeof uv);
            std::memcpy(both.data(), pos, sizeof pos);
            std::memcpy(both.data() + sizeof pos, uv, sizeof uv);
            const buffer_handle one = k.buffer(buffer_kind::vertex, both, "positions+uvs");
            s.bind_pipeline({.pipeline = p_separate});
            s.bind_vertex_buffer({.stream = 0, .buffer = one, .offset = 0});
            s.bind_vertex_buffer({.stream = 1, .buffer = one, .offset = sizeof pos});
        }
        s.bind_parameters({.parameters = params});
        s.bind_index_buffer({.buffer = u16 ? indices16 : indices32,
                             .format = std::uint32_t(u16 ? index_type::u16 : index_type::u32)});
        s.bind_instances({.buffer = k.identity_instance()});
        s.draw_indexed({.index_count = 6, .instance_count = 1});
    }
    s.end_pass({});
    return k.run(s);
}

std::vector<probe> vertex_format_probes() {
    std::vector<probe> out;
    static const char* names[4] = {"interleaved, u32", "interleaved, u16", "two buffers, u32", "one buffer at two offsets, u16"};
    for (std::uint32_t q = 0; q < 4; ++q) {
        const std::uint32_t x = (q % 2) * 32, y = (q / 2) * 32;
        out.push_back({x + 8, y + 8, red, 0, std::string(names[q]) + ": texel (0, 0)"});
        out.push_back({x + 24, y + 8, green, 0, std::string(names[q]) + ": texel (1, 0)"});
        out.push_back({x + 8, y + 24, blue, 0, std::string(names[q]) + ": texel (0, 1)"});
        out.push_back({x + 24, y + 24, white, 0, std::string(names[q]) + ": texel (1, 1)"});
    }
    return out;
}

}  // namespace

void add_raster_scenes(std::vector<conformance_scene>& out) {
    out.push_back({
        .name = "clear",
        .what = "clearing fills every pixel with the clear colour",
        .probes = {{0, 0, bg, 0, "bottom-left corner"}, {63, 63, bg, 0, "top-right corner"}, {20, 40, bg, 0, "inside"}},
        .draw = [](scene_kit& k) {
            command_stream s;
            k.begin(s, {}, background);
            s.end_pass({});
            return k.run(s);
        },
    });
    out.push_back({
        .name = "viewport_scissor",
        .what = "a quarter viewport maps clip space to its rectangle; a scissor clips a full-screen quad",
        .probes = {{0, 0, yellow, 0, "viewport origin"}, {31, 31, yellow, 0, "viewport's last pixel"},
                   {32, 31, bg, 0, "right of the viewport"}, {31, 32, bg, 0, "above the viewport"},
                   {40, 8, magenta, 0, "scissor's first pixel"}, {55, 15, magenta, 0, "scissor's last pixel"},
                   {56, 15, bg, 0, "right of the scissor"}, {45, 16, bg, 0, "above the scissor"}},
        .draw = [](scene_kit& k) {
            const pipeline_handle p = k.pipeline("flat_color", false);
            const buffer_handle full = k.quad(-1, -1, 1, 1);
            command_stream s;
            k.begin(s, {}, background);
            s.set_viewport({.x = 0, .y = 0, .width = 32, .height = 32});
            k.draw(s, p, k.color({1, 1, 0, 1}), full);
            s.set_viewport({.x = 0, .y = 0, .width = 64, .height = 64});
            s.set_scissor({.enabled = 1, .x = 40, .y = 8, .width = 16, .height = 8});
            k.draw(s, p, k.color({1, 0, 1, 1}), full);
            s.set_scissor({.enabled = 0});
            s.end_pass({});
            return k.run(s);
        },
    });
    out.push_back({
        .name = "winding_culling",
        .what = "counter-clockwise triangles are front faces: back-face culling drops the clockwise one, "
                "front-face culling the counter-clockwise one, no culling keeps either",
        .probes = {{16, 26, green, 0, "front face, culling back faces"},
                   {48, 26, bg, 0, "back face, culling back faces"},
                   {32, 55, blue, 0, "back face, no culling"},
                   {32, 3, bg, 0, "front face, culling front faces"}},
        .draw = [](scene_kit& k) {
            const pipeline_handle cull_back = k.pipeline("flat_color", false, cull_mode::back);
            const pipeline_handle cull_front = k.pipeline("flat_color", false, cull_mode::front);
            const pipeline_handle cull_none = k.pipeline("flat_color", false, cull_mode::none);
            command_stream s;
            k.begin(s, {}, background);
            k.draw(s, cull_back, k.color({0, 1, 0, 1}), k.triangle({-0.9f, -0.5f}, {-0.1f, -0.5f}, {-0.5f, 0.5f}), 3);
            k.draw(s, cull_back, k.color({1, 0, 0, 1}), k.triangle({0.1f, -0.5f}, {0.5f, 0.5f}, {0.9f, -0.5f}), 3);
            k.draw(s, cull_none, k.color({0, 0, 1, 1}), k.triangle({-0.4f, 0.6f}, {0.0f, 0.95f}, {0.4f, 0.6f}), 3);
            k.draw(s, cull_front, k.color({1, 1, 1, 1}), k.triangle({-0.4f, -0.95f}, {0.4f, -0.95f}, {0.0f, -0.6f}), 3);
            s.end_pass({});
            return k.run(s);
        },
    });
    for (bool near_first : {true, false}) {
        out.push_back({
            .name = near_first ? "depth_near_first" : "depth_far_first",
            .what = std::string("the depth test keeps the nearer quad, drawn ") + (near_first ? "first" : "last"),
            .probes = {{32, 32, red, 0, "near quad"}, {8, 8, blue, 0, "far quad only"}, {1, 1, bg, 0, "background"}},
            .draw = [near_first](scene_kit& k) { return draw_depth(k, near_first); },
        });
    }
    out.push_back({
        .name = "texture_nearest",
        .what = "nearest sampling returns the texel under each pixel (texture row 0 at v = 0)",
        .probes = {{10, 10, red, 0, "texel (0, 0)"}, {50, 10, green, 0, "texel (1, 0)"},
                   {10, 50, blue, 0, "texel (0, 1)"}, {50, 50, white, 0, "texel (1, 1)"}},
        .draw = [](scene_kit& k) {
            command_stream s;
            k.begin(s, {}, background);
            k.draw(s, k.pipeline("textured", true), k.color({1, 1, 1, 1}, {{k.checker(), {texture_filter::nearest, false}}}),
                   k.quad(-1, -1, 1, 1));
            s.end_pass({});
            return k.run(s);
        },
    });
    {
        std::vector<probe> probes;
        for (auto [x, y] : {std::pair{31, 31}, {20, 40}, {5, 58}, {45, 12}})
            probes.push_back({std::uint32_t(x), std::uint32_t(y), to_rgba8(test::bilinear_checker((centre_of(x, y) + 1.0f) * 0.5f)),
                              2, "bilinear weights of the four texels"});
        out.push_back({
            .name = "texture_linear",
            .what = "linear sampling blends the four nearest texels by their distance",
            .kind = scene_kind::shaded,
            .probes = probes,
            .draw = [](scene_kit& k) {
                command_stream s;
                k.begin(s, {}, background);
                k.draw(s, k.pipeline("textured", true),
                       k.color({1, 1, 1, 1}, {{k.checker(), {texture_filter::linear, false}}}), k.quad(-1, -1, 1, 1));
                s.end_pass({});
                return k.run(s);
            },
        });
    }
    out.push_back({
        .name = "texture_mipmap",
        .what = "mipmapped minification: quads of 4, 2 and 1 pixels sample levels that average the checker",
        .kind = scene_kind::shaded,
        .probes = {{57, 17, {128, 128, 0, 255}, 3, "4-pixel quad: level 2"},
                   {61, 16, {128, 128, 0, 255}, 3, "2-pixel quad: level 3"},
                   {62, 16, {128, 128, 0, 255}, 3, "1-pixel quad: level 4, the average"},
                   {62, 17, bg, 0, "above the 1-pixel quad"}},
        .draw = draw_mipmaps,
    });
    out.push_back({
        .name = "srgb_target",
        .what = "an sRGB target stores linear colours encoded (0.5 -> 188, 0.214 -> 128)",
        .kind = scene_kind::shaded,
        .width = 16,
        .height = 16,
        .probes = {{12, 8, {188, 0, 255, 255}, 1, "cleared to linear (0.5, 0, 1)"},
                   {3, 8, {128, 188, 0, 255}, 1, "drawn in linear (0.214, 0.5, 0)"}},
        .draw = [](scene_kit& k) {
            const render_target_handle t = k.target({.name = "conformance.srgb", .width = 16, .height = 16,
                                                     .color_format = texture_format::srgb8_alpha8});
            command_stream s;
            k.begin(s, t, {0.5f, 0.0f, 1.0f, 1.0f});
            k.draw(s, k.pipeline("flat_color", false), k.color({0.214f, 0.5f, 0.0f, 1.0f}), k.quad(-1, -1, 0, 1));
            s.end_pass({});
            return k.run(s, t);
        },
    });
    out.push_back({
        .name = "render_to_texture",
        .what = "a 32x32 target drawn in one pass is sampled by the next",
        .probes = {{10, 32, red, 0, "the target's red left half"}, {54, 32, green, 0, "the target's green clear"}},
        .draw = [](scene_kit& k) {
            const render_target_handle t = k.target({.name = "conformance.rt", .width = 32, .height = 32});
            auto texture = k.get_backend().target_texture(t);
            if (!texture) return result<image_rgba8>(texture.err());
            command_stream s;
            k.begin(s, t, {0, 1, 0, 1}, clear_color_bit | clear_depth_bit, 32, 32);
            k.draw(s, k.pipeline("flat_color", false), k.color({1, 0, 0, 1}), k.quad(-1, -1, 0, 1));
            s.end_pass({});
            k.begin(s, {}, background);
            k.draw(s, k.pipeline("textured", true), k.color({1, 1, 1, 1}, {{*texture, {texture_filter::nearest, false}}}),
                   k.quad(-1, -1, 1, 1));
            s.end_pass({});
            return k.run(s);
        },
    });
    out.push_back({
        .name = "layers_depth_clear",
        .what = "two layers: a near sky box, then a depth clear, then a farther world quad that shows over it",
        .probes = {{32, 32, red, 0, "world quad behind the sky's depth"}, {4, 4, {51, 102, 204, 255}, 0, "sky"}},
        .draw = [](scene_kit& k) {
            const pipeline_handle p = k.pipeline("flat_color", false);
            command_stream s;
            k.begin(s, {}, background);
            k.draw(s, p, k.color({0.2f, 0.4f, 0.8f, 1.0f}), k.quad(-1, -1, 1, 1, -0.5f));
            s.end_pass({});
            k.begin(s, {}, background, clear_depth_bit);  // keep the colour, clear the depth
            k.draw(s, p, k.color({1, 0, 0, 1}), k.quad(-0.5f, -0.5f, 0.5f, 0.5f, -5.0f));
            s.end_pass({});
            return k.run(s);
        },
    });
    out.push_back({
        .name = "hud_overlay",
        .what = "an overlay in pixel coordinates without depth test draws over a nearer world",
        .probes = {{10, 55, white, 0, "HUD panel"}, {40, 4, red, 0, "HUD bar"}, {32, 32, green, 0, "world"}},
        .draw = [](scene_kit& k) {
            command_stream s;
            k.begin(s, {}, background);
            k.draw(s, k.pipeline("flat_color", false), k.color({0, 1, 0, 1}), k.quad(-1, -1, 1, 1, -0.2f));
            s.end_pass({});
            k.begin(s, {}, background, 0);
            k.set_camera(s, glm::orthoRH_ZO(0.0f, 64.0f, 0.0f, 64.0f, -1.0f, 1.0f));
            const pipeline_handle hud = k.pipeline("flat_color", false, cull_mode::none, false);
            k.draw(s, hud, k.color({1, 1, 1, 1}), k.quad(4, 48, 20, 60, 0.0f));
            k.draw(s, hud, k.color({1, 0, 0, 1}), k.quad(24, 2, 60, 6, 0.0f));
            s.end_pass({});
            return k.run(s);
        },
    });
    out.push_back({
        .name = "vertex_formats",
        .what = "interleaved and separate vertex streams (two buffers, or one at two offsets), u16 and u32 indices",
        .probes = vertex_format_probes(),
        .draw = draw_vertex_formats,
    });
    out.push_back({
        .name = "resized_target",
        .what = "a target destroyed and made again at another size (48x24) draws at the new size",
        .width = 48,
        .height = 24,
        .probes = {{4, 12, red, 0, "left third"}, {40, 12, bg, 0, "background"}, {47, 23, bg, 0, "last pixel"}},
        .draw = [](scene_kit& k) {
            const render_target_handle small = k.target({.name = "conformance.small", .width = 32, .height = 32});
            command_stream first;
            k.begin(first, small, {0, 1, 0, 1}, clear_color_bit | clear_depth_bit, 32, 32);
            first.end_pass({});
            if (auto img = k.run(first, small); !img || img->width != 32)
                return img ? result<image_rgba8>(make_error(log_code::invalid_argument, "the 32x32 target read back at another size"))
                           : img;
            if (status st = k.get_backend().destroy(small); !st) return result<image_rgba8>(st.err());
            const render_target_handle t = k.target({.name = "conformance.resized", .width = 48, .height = 24});
            command_stream s;
            k.begin(s, t, background, clear_color_bit | clear_depth_bit, 48, 24);
            k.draw(s, k.pipeline("flat_color", false), k.color({1, 0, 0, 1}), k.quad(-1, -1, -1.0f / 3.0f, 1));
            s.end_pass({});
            return k.run(s, t);
        },
    });
}

}  // namespace pace::conformance
