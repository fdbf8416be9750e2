// Scenes of the backend interface's GPU work and target formats: draws whose arguments and count
// a compute pass wrote, multisampled targets resolved, a depth24_stencil8 target, and a
// parameter block and a texture rewritten between passes, in the stream's order.
#include <glm/gtc/matrix_transform.hpp>

#include "pace/stream/barrier.hpp"
#include "scene.hpp"

namespace pace::conformance {

namespace {

const glm::vec4 background{0.0f, 0.0f, 0.0f, 1.0f};
const rgba8 bg{0, 0, 0, 255}, red{255, 0, 0, 255}, green{0, 255, 0, 255}, blue{0, 0, 255, 255};

result<image_rgba8> failure(std::string message) { return make_error(log_code::invalid_argument, std::move(message)); }

// Writes three records (left, middle and right quads of a row of three) and a count of 2.
const char* write_draws = R"(#version 450
#include "pace.glsl"
layout(local_size_x = 1) in;
struct draw_record { uint index_count, instance_count, first_index; int base_vertex; uint first_instance; };
PACE_STORAGE(0) writeonly buffer draw_args { draw_record draws[3]; } draws_;
PACE_STORAGE(1) writeonly buffer draw_count { uint count; } count_;
void main() {
    for (int q = 0; q < 3; ++q) draws_.draws[q] = draw_record(6u, 1u, 0u, 4 * q, 0u);
    count_.count = 2u;
}
)";

// Three quads in a row (x from -0.9, 0.6 wide, 0.1 apart), one mesh at base vertices 0, 4, 8;
// `y0` and `y1` their bottom and top.
buffer_handle row_of_quads(scene_kit& k, float y0, float y1) {
    std::vector<quad_vertex> v;
    for (int q = 0; q < 3; ++q) {
        const float x0 = -0.9f + 0.6f * float(q) + 0.05f, x1 = x0 + 0.5f;
        v.insert(v.end(), {{{x0, y0, -1}, {0, 0}}, {{x1, y0, -1}, {1, 0}}, {{x1, y1, -1}, {1, 1}}, {{x0, y1, -1}, {0, 1}}});
    }
    auto h = k.get_backend().create_buffer({.name = "conformance.row", .initial_data = std::as_bytes(std::span(v))});
    return h ? *h : buffer_handle{};
}

result<image_rgba8> draw_indirect(scene_kit& k) {
    backend& b = k.get_backend();
    if (status s = b.create_program({.name = "conformance.write_draws", .compute_source = write_draws}); !s) return s.err();
    auto writer = b.create_compute_pipeline({.name = "conformance.write_draws", .program = "conformance.write_draws"});
    if (!writer) return writer.err();
    auto args = b.create_buffer({.name = "conformance.draw_args", .kind = buffer_kind::storage, .size = 3 * sizeof(draw_indexed_arguments)});
    auto count = b.create_buffer({.name = "conformance.draw_count", .kind = buffer_kind::storage, .size = 4});
    if (!args || !count) return failure("storage buffers could not be made");
    const pipeline_handle p = k.pipeline("flat_color", false);
    const buffer_handle top = row_of_quads(k, 0.2f, 0.8f), bottom = row_of_quads(k, -0.8f, -0.2f);
    command_stream s;
    s.bind_compute_pipeline({.pipeline = *writer});
    s.bind_storage({.slot = 0, .buffer = *args});
    s.bind_storage({.slot = 1, .buffer = *count});
    s.dispatch({.x = 1, .y = 1, .z = 1});
    s.barrier({.before = access::compute_write, .after = access::indirect});
    k.begin(s, {}, background, clear_color_bit | clear_depth_bit);
    s.bind_pipeline({.pipeline = p});
    s.bind_index_buffer({.buffer = k.quad_indices(), .format = std::uint32_t(index_type::u32)});
    s.bind_instances({.buffer = k.identity_instance()});
    // Top row: all three records. Bottom row: as many as the GPU's count says (2 of 3).
    s.bind_parameters({.parameters = k.color({1, 0, 0, 1})});
    s.bind_vertex_buffer({.stream = 0, .buffer = top});
    s.draw_indexed_indirect({.buffer = *args, .draw_count = 3});
    s.bind_parameters({.parameters = k.color({0, 0, 1, 1})});
    s.bind_vertex_buffer({.stream = 0, .buffer = bottom});
    s.draw_indexed_indirect_count({.buffer = *args, .count_buffer = *count, .max_draws = 3});
    s.end_pass({});
    auto img = k.run(s);
    (void)b.finish();
    (void)b.destroy(*args);
    (void)b.destroy(*count);
    return img;
}

// A triangle whose slanted edges cross pixels at every coverage, drawn into a target of
// `samples` samples a pixel and read back resolved.
result<image_rgba8> draw_multisampled(scene_kit& k, std::uint32_t samples) {
    const render_target_handle target = k.target({.name = "conformance.msaa", .width = 64, .height = 64, .samples = samples});
    const pipeline_handle p = k.pipeline("flat_color", false);
    command_stream s;
    k.begin(s, target, background, clear_color_bit | clear_depth_bit);
    k.draw(s, p, k.color({1, 1, 1, 1}), k.triangle({-0.9f, -0.8f}, {0.85f, -0.35f}, {-0.2f, 0.9f}), 3);
    s.end_pass({});
    // A second pass into the same target loads what the first drew.
    k.begin(s, target, background, 0);
    k.draw(s, p, k.color({1, 0, 0, 1}), k.quad(0.5f, 0.5f, 0.9f, 0.9f));
    s.end_pass({});
    return k.run(s, target);
}

// Near then far: the far quad (drawn second) is hidden where the near one is.
result<image_rgba8> draw_depth24(scene_kit& k) {
    const render_target_handle target =
        k.target({.name = "conformance.depth24", .width = 64, .height = 64, .depth_format = texture_format::depth24_stencil8});
    const pipeline_handle p = k.pipeline("flat_color", false);
    command_stream s;
    k.begin(s, target, background, clear_color_bit | clear_depth_bit);
    k.draw(s, p, k.color({0, 1, 0, 1}), k.quad(-0.75f, -0.75f, 0.25f, 0.25f, -1.0f));
    k.draw(s, p, k.color({0, 0, 1, 1}), k.quad(-0.25f, -0.25f, 0.75f, 0.75f, -1.001f));
    s.end_pass({});
    return k.run(s, target);
}

// One block, red for the first pass's quad; rewritten to green before the second pass's.
result<image_rgba8> draw_updates(scene_kit& k) {
    const parameter_block_handle block = k.color({1, 0, 0, 1});
    const std::uint8_t white[4 * 4] = {255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255};
    auto texture = k.get_backend().create_texture(
        {.name = "conformance.updated", .width = 2, .height = 2, .pixels = std::as_bytes(std::span(white))});
    if (!texture) return texture.err();
    const parameter_block_handle textured = k.color({1, 1, 1, 1}, {{*texture, {.filter = texture_filter::nearest, .repeat = false}}});
    const pipeline_handle flat = k.pipeline("flat_color", false);
    const pipeline_handle tex = k.pipeline("textured", true);
    command_stream s;
    k.begin(s, {}, background, clear_color_bit | clear_depth_bit);
    k.draw(s, flat, block, k.quad(-0.9f, 0.1f, -0.1f, 0.9f));
    k.draw(s, tex, textured, k.quad(-0.9f, -0.9f, -0.1f, -0.1f));
    s.end_pass({});
    const glm::vec4 now_green{0, 1, 0, 1};
    s.update_parameters({.parameters = block, .data = s.add_data(std::as_bytes(std::span(&now_green, 1)))});
    const std::uint8_t blue_texel[4] = {0, 0, 255, 255};
    s.update_texture({.texture = *texture, .x = 1, .y = 0, .width = 1, .height = 1, .data = s.add_data(std::as_bytes(std::span(blue_texel)))});
    k.begin(s, {}, background, 0);
    k.draw(s, flat, block, k.quad(0.1f, 0.1f, 0.9f, 0.9f));
    k.draw(s, tex, textured, k.quad(0.1f, -0.9f, 0.9f, -0.1f));
    s.end_pass({});
    auto img = k.run(s);
    (void)k.get_backend().finish();
    (void)k.get_backend().destroy(*texture);
    return img;
}

}  // namespace

void add_gpu_scenes(std::vector<conformance_scene>& out) {
    out.push_back({
        .name = "indirect_draws",
        .what = "draw_indexed_indirect draws the three records a compute pass wrote; the counted variant draws the "
                "two its GPU-written count says",
        .probes = {{9, 48, red, 0, "top row, record 0"}, {32, 48, red, 0, "top row, record 1"}, {54, 48, red, 0, "top row, record 2"},
                   {9, 16, blue, 0, "bottom row, record 0"}, {32, 16, blue, 0, "bottom row, record 1"},
                   {54, 16, bg, 0, "bottom row, record 2: past the count"}},
        .draw = draw_indirect,
    });
    // 4x: what llvmpipe and lavapipe both draw (2x is tested where a device has it, test_target_formats.cpp).
    out.push_back({
        .name = "msaa_4x",
        .what = "a 4-sample target resolves into its colour texture as each pass ends: edge pixels take the share of "
                "samples covered; a second pass loads the first's samples",
        .probes = {{20, 20, {255, 255, 255, 255}, 0, "inside the triangle"},
                   {60, 5, bg, 0, "outside"},
                   {56, 56, red, 0, "the second pass's quad"}},
        .draw = [](scene_kit& k) { return draw_multisampled(k, 4); },
    });
    out.push_back({
        .name = "depth24_stencil8",
        .what = "a target with depth24_stencil8 depth keeps the nearer of two overlapping quads",
        .probes = {{20, 20, green, 0, "the near quad alone"},
                   {36, 36, green, 0, "the overlap: the near quad"},
                   {50, 50, blue, 0, "the far quad alone"},
                   {5, 60, bg, 0, "neither"}},
        .draw = draw_depth24,
    });
    out.push_back({
        .name = "updates_between_passes",
        .what = "update_parameters and update_texture between passes: the first pass draws the old constants and "
                "texels, the second the new",
        .probes = {{16, 48, red, 0, "first pass: the block as made"},
                   {48, 48, green, 0, "second pass: the block rewritten"},
                   {24, 8, {255, 255, 255, 255}, 0, "first pass: texel (1, 0) as made"},
                   {56, 8, blue, 0, "second pass: texel (1, 0) rewritten"},
                   {40, 8, {255, 255, 255, 255}, 0, "second pass: texel (0, 0) kept"}},
        .draw = draw_updates,
    });
}

}  // namespace pace::conformance
