// Scenes of the multi-pass renderer (thesis 3.3.6): a shadow map one pass draws and the next
// samples, a post-process pass over an off-screen target, and the material kinds the queue
// handles: textured from an OBJ's MTL, translucent after opaque, and multi-pass.
#include <algorithm>
#include <cmath>
#include <memory>

#include "pace/frame/instance.hpp"
#include "pace/assets/obj_import.hpp"
#include "pace/passes/post_process_pass.hpp"
#include "pace/passes/shadow_map_pass.hpp"
#include "pace/scenes/pacemark_scene.hpp"
#include "renderer_scene.hpp"

#ifndef PACE_CONFORMANCE_DATA_DIR
#error "PACE_CONFORMANCE_DATA_DIR must name conformance/data"
#endif

namespace pace::conformance {

namespace {

result<image_rgba8> failure(std::string message) { return make_error(log_code::invalid_argument, std::move(message)); }

glm::mat4 at(glm::vec3 position, float scale = 1.0f) {
    return glm::translate(glm::mat4(1.0f), position) * glm::scale(glm::mat4(1.0f), glm::vec3(scale));
}

// ---- shadow_map ------------------------------------------------------------------------------
// A box floats over a ground quad, lit along (-1, -1, 0); a camera looks straight down on both
// (orthographic over x, z in [-2, 2]: 16 pixels a unit, screen x = world x, row 0 at z = +2).
// The box (x in [0, 1], y in [1, 2], z in [-0.5, 0.5]) casts its shadow on the ground at
// x in [-2, 0]; the ground has no "shadow" material pass, so it casts nothing. (The ground, the
// light and the pixel mapping: renderer_scene.hpp.)
const glm::vec4 box_colour{0.9f, 0.3f, 0.2f, 1.0f};

result<image_rgba8> draw_shadow_map(scene_kit& k) {
    auto made = shadow_map_pass::create(k.get_backend(), 256, {.direction = {-1, -1, 0}, .centre = {0, 0, 0}, .extent = 3});
    if (!made) return made.err();
    shadow_map_pass& shadow = **made;
    renderer_scene rs(k, std::move(*made));
    const mesh_data ground = ground_quad(2.0f), box = pacemark::make_shaded_box();
    const pipeline_handle receive = k.pipeline({.name = "conformance.shadowed", .program = "shadowed",
                                                .format = interleaved_format(box), .cull = cull_mode::none});
    const pipeline_handle cast = k.pipeline({.name = "conformance.depth_only", .program = "depth_only",
                                             .format = interleaved_format(box).with_only({vertex_semantic::position}),
                                             .instance_inputs = instance_input::transform,
                                             .cull = cull_mode::none});
    const std::uint8_t white[4] = {255, 255, 255, 255};
    const texture_handle base = k.texture(1, 1, white, false);
    auto receiver = [&](const char* name, glm::vec4 colour) {
        const parameter_block_desc d = shadow.receiver_parameters(name, colour, shadow_ambient, base);
        return k.constants(std::span(d.constants), d.textures);
    };
    auto ground_material = rs.db.add_material({.name = "ground", .passes = {{receive, receiver("ground", ground_colour)}}});
    auto box_material = rs.db.add_material(
        {.name = "box",
         .passes = {{receive, receiver("box", box_colour)}, {cast, {}, material_context::shadow}}});
    if (!ground_material) return ground_material.err();
    if (!box_material) return box_material.err();
    auto ground_mesh = rs.db.add_mesh(ground, std::span(&*ground_material, 1));
    auto box_mesh = rs.db.add_mesh(box, std::span(&*box_material, 1));
    if (!ground_mesh) return ground_mesh.err();
    if (!box_mesh) return box_mesh.err();
    rs.r.submit(instance(*ground_mesh, glm::mat4(1.0f)));
    rs.r.submit(instance(*box_mesh, at({0.5f, 1.5f, 0.0f})));
    rs.world->clear_color = {0, 0, 0, 1};
    rs.world->camera.look_at({0, 5, 0}, {0, 0, 0}, {0, 0, -1});
    rs.world->camera.set_orthographic(-2, 2, -2, 2, 0.1f, 10.0f);
    if (status st = rs.r.render(); !st) return st.err();
    if (k.failed()) return k.read();
    // (With GPU culling the device, not the queue, knows the jobs it draws: the batches, one per face.)
    if ((k.culling() == culling_mode::cpu ? shadow.stats().jobs : shadow.stats().batches) != 6)
        return failure("the shadow map queued " + std::to_string(shadow.stats().jobs) + " jobs in " +
                       std::to_string(shadow.stats().batches) + " batches; expected the box's 6 faces (the ground has no shadow pass)");
    auto shadowed = k.read();
    if (!shadowed) return shadowed;
    // The pass off: its map is cleared, and only the shadow (with its penumbra) lights up.
    shadow.enabled = false;
    if (status st = rs.r.render(); !st) return st.err();
    auto unshadowed = k.read();
    if (!unshadowed) return unshadowed;
    std::uint32_t changed = 0;
    for (std::uint32_t row = 0; row < 64; ++row)
        for (std::uint32_t x = 0; x < 64; ++x) {
            if (shadowed->at(x, row) == unshadowed->at(x, row)) continue;
            ++changed;
            if (x > column_of(0.0f) + 1 || row + 1 < row_of(0.5f) || row > row_of(-0.5f) + 1)
                return failure("turning the shadow map off changed pixel (" + std::to_string(x) + ", " + std::to_string(row) +
                               "), outside the shadow");
        }
    if (changed < 32 * 16) return failure("turning the shadow map off changed only " + std::to_string(changed) + " pixels");
    return shadowed;
}

// ---- post ------------------------------------------------------------------------------------
// The world draws into a 64x64 target: a white square (glows) and a grey one (too dark to glow)
// on black; the post pass writes the frame from it. Its settings, and a reference on the CPU
// of what shaders/post.frag computes, so every pixel's value is known.
const post_process_pass::settings post_settings{.exposure = 1.0f, .glow_strength = 0.8f, .glow_threshold = 0.7f,
                                                .glow_step = 2.0f};

// The source as the world pass draws it: rows and columns [32, 48) white, [4, 28) grey.
image_rgba8 post_source() {
    image_rgba8 img{64, 64, std::vector<std::uint8_t>(64 * 64 * 4, 0)};
    const rgba8 grey = to_rgba8({0.5f, 0.5f, 0.5f, 1.0f});
    for (std::uint32_t y = 0; y < 64; ++y)
        for (std::uint32_t x = 0; x < 64; ++x) {
            std::uint8_t* p = &img.pixels[(std::size_t(y) * 64 + x) * 4];
            p[3] = 255;
            if (x >= 32 && x < 48 && y >= 32 && y < 48) p[0] = p[1] = p[2] = 255;
            else if (x >= 4 && x < 28 && y >= 4 && y < 28) p[0] = grey.r, p[1] = grey.g, p[2] = grey.b;
        }
    return img;
}

rgba8 post_reference(const image_rgba8& src, std::uint32_t x, std::uint32_t y) {
    const float weights[5] = {1, 4, 6, 4, 1};
    const auto& s = post_settings;
    const int step = std::max(int(s.glow_step), 1);
    auto texel = [&](int tx, int ty, int c) {
        tx = std::clamp(tx, 0, int(src.width) - 1);
        ty = std::clamp(ty, 0, int(src.height) - 1);
        const rgba8 t = src.at(std::uint32_t(tx), std::uint32_t(ty));
        return float(c == 0 ? t.r : c == 1 ? t.g : t.b) / 255.0f;
    };
    rgba8 out{0, 0, 0, 255};
    for (int c = 0; c < 3; ++c) {
        float glow = 0;
        for (int j = 0; j < 5; ++j)
            for (int i = 0; i < 5; ++i)
                glow += weights[i] * weights[j] *
                        std::max(texel(int(x) + (i - 2) * step, int(y) + (j - 2) * step, c) - s.glow_threshold, 0.0f);
        const float v = texel(int(x), int(y), c) + s.glow_strength * glow / 256.0f;
        const float mapped = (1.0f - std::exp(-v * s.exposure)) / (1.0f - std::exp(-s.exposure));
        const auto v8 = std::uint8_t(std::lround(std::clamp(mapped, 0.0f, 1.0f) * 255.0f));
        (c == 0 ? out.r : c == 1 ? out.g : out.b) = v8;
    }
    return out;
}

result<image_rgba8> draw_post(scene_kit& k) {
    renderer_scene rs(k);
    const render_target_handle scene_target = k.target({.name = "conformance.scene", .width = 64, .height = 64});
    auto source = k.get_backend().target_texture(scene_target);
    if (!source) return source.err();
    const mesh_data quad = unit_quad();
    const pipeline_handle p = k.pipeline({.name = "conformance.post_world", .program = "flat_color",
                                          .format = interleaved_format(quad), .cull = cull_mode::none});
    auto white = rs.db.add_material({.name = "white", .passes = {{p, k.color({1, 1, 1, 1})}}});
    auto grey = rs.db.add_material({.name = "grey", .passes = {{p, k.color({0.5f, 0.5f, 0.5f, 1})}}});
    if (!white || !grey) return (!white ? white : grey).err();
    auto mesh = rs.db.add_mesh(quad, std::span(&*white, 1));
    if (!mesh) return mesh.err();
    rs.r.submit(instance(*mesh, at({0.5f, 0.5f, 0.0f})));
    rs.r.submit(instance(*mesh, at({-1.0f, -1.0f, 0.0f}, 1.5f), *grey));
    rs.world->target = scene_target;
    rs.world->clear_color = {0, 0, 0, 1};
    rs.world->camera.look_at({0, 0, 5}, {0, 0, 0});
    rs.world->camera.set_orthographic(-2, 2, -2, 2, 0.1f, 10.0f);
    auto post = post_process_pass::create(k.get_backend(), *source, post_settings);
    if (!post) return post.err();
    rs.r.add_pass(std::move(*post));
    if (status st = rs.r.render(); !st) return st.err();
    if (k.failed()) return k.read();
    auto drawn = k.read(scene_target);
    if (!drawn) return drawn;
    if (drawn->pixels != post_source().pixels) return failure("the world pass did not draw the expected source into its target");
    auto frame = k.read();
    if (!frame) return frame;
    // Every pixel against the CPU reference: the blur's taps and the curve, not just the probes.
    const image_rgba8 src = post_source();
    for (std::uint32_t y = 0; y < 64; ++y)
        for (std::uint32_t x = 0; x < 64; ++x) {
            const rgba8 want = post_reference(src, x, y), got = frame->at(x, y);
            const int worst = std::max({std::abs(got.r - want.r), std::abs(got.g - want.g), std::abs(got.b - want.b)});
            if (worst > 2)
                return failure("post pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") is " + std::to_string(got.r) +
                               " " + std::to_string(got.g) + " " + std::to_string(got.b) + ", the reference " +
                               std::to_string(want.r) + " " + std::to_string(want.g) + " " + std::to_string(want.b));
        }
    return frame;
}

// ---- textured --------------------------------------------------------------------------------
// An OBJ quad whose MTL names a 4x4 PNG (map_Kd, beside the MTL), loaded with stb_image and
// sampled nearest: each texel covers 16x16 pixels.
rgba8 checker4_texel(std::uint32_t i, std::uint32_t j) {  // j from the bottom of the picture
    return {std::uint8_t(80 * i), std::uint8_t(80 * j), std::uint8_t(255 - 30 * (i + j)), 255};
}

result<image_rgba8> draw_textured(scene_kit& k) {
    auto data = import_obj(std::string(PACE_CONFORMANCE_DATA_DIR) + "/textured_quad.obj");
    if (!data) return data.err();
    if (data->materials.size() != 1 || data->materials[0].diffuse_texture.empty())
        return failure("textured_quad.obj: expected one material with a map_Kd");
    auto picture = read_png(data->materials[0].diffuse_texture);
    if (!picture) return picture.err();
    const texture_handle texture = k.texture(picture->width, picture->height, picture->pixels, false);
    renderer_scene rs(k);
    const pipeline_handle p = k.pipeline({.name = "conformance.textured", .program = "textured",
                                          .format = interleaved_format(*data), .cull = cull_mode::back});
    auto m = rs.db.add_material({.name = data->materials[0].name,
                                 .passes = {{p, k.color(data->materials[0].diffuse,
                                                        {{texture, {.filter = texture_filter::nearest, .repeat = false}}})}}});
    if (!m) return m.err();
    auto mesh = rs.db.add_mesh(*data, std::span(&*m, 1));
    if (!mesh) return mesh.err();
    rs.r.submit(instance(*mesh, glm::mat4(1.0f)));
    rs.world->camera.look_at({0, 0, 3}, {0, 0, 0});
    rs.world->camera.set_orthographic(-1, 1, -1, 1, 0.1f, 10.0f);
    if (status st = rs.r.render(); !st) return st.err();
    return k.read();
}

std::vector<probe> textured_probes() {
    std::vector<probe> out;
    for (auto [i, j] : {std::pair{0u, 0u}, {3u, 0u}, {1u, 2u}, {3u, 3u}, {0u, 3u}})
        out.push_back({16 * i + 8, 16 * j + 8, checker4_texel(i, j), 0,
                       "texel (" + std::to_string(i) + ", " + std::to_string(j) + ") from the picture's bottom left"});
    return out;
}

// ---- translucent -----------------------------------------------------------------------------
// A half-transparent green quad in front of an opaque red one, submitted before it. Drawn in
// submission order, the red quad (behind, but the glass writes no depth) would cover the glass;
// the queue draws opaque jobs first, so the glass blends over the red.
result<image_rgba8> draw_translucent_after_opaque(scene_kit& k) {
    renderer_scene rs(k);
    const mesh_data quad = unit_quad();
    const auto [opaque, blended] = make_glass_pipelines(k);
    auto red = rs.db.add_material({.name = "red", .passes = {{opaque, k.color({1, 0, 0, 1})}}});
    auto glass = rs.db.add_material({.name = "glass", .passes = {{blended, k.color({0, 1, 0, 0.5f})}}, .translucent = true});
    if (!red || !glass) return (!red ? red : glass).err();
    auto mesh = rs.db.add_mesh(quad, std::span(&*red, 1));
    if (!mesh) return mesh.err();
    rs.r.submit(instance(*mesh, at({-0.25f, 0.0f, -1.0f}), *glass));  // nearer, first
    rs.r.submit(instance(*mesh, at({0.25f, 0.0f, -3.0f})));             // farther, after
    rs.world->clear_color = {0, 0, 0, 1};
    rs.world->camera.look_at({0, 0, 1}, {0, 0, 0});
    rs.world->camera.set_orthographic(-1, 1, -1, 1, 0.1f, 10.0f);
    if (status st = rs.r.render(); !st) return st.err();
    return k.read();
}

// ---- multi_pass ------------------------------------------------------------------------------
// A material of two passes: an opaque blue base, then half-transparent white over it at equal
// depth (less_equal, no depth write). The queue draws each batch once per pass, in pass order;
// the other order would leave the base alone (its depth write hides the white pass's result).
const glm::vec4 multi_base{0.2f, 0.4f, 0.8f, 1.0f};

result<image_rgba8> draw_multi_pass(scene_kit& k) {
    renderer_scene rs(k);
    const mesh_data quad = unit_quad();
    const pipeline_handle base = k.pipeline({.name = "conformance.base", .program = "flat_color",
                                             .format = interleaved_format(quad), .cull = cull_mode::none});
    const pipeline_handle coat = k.pipeline({.name = "conformance.coat", .program = "flat_color",
                                             .format = interleaved_format(quad), .cull = cull_mode::none, .depth_test = true,
                                             .depth_write = false, .depth_compare = compare_op::less_equal,
                                             .blend = blend_mode::alpha});
    auto two = rs.db.add_material({.name = "two_pass", .passes = {{base, k.color(multi_base)}, {coat, k.color({1, 1, 1, 0.5f})}}});
    auto one = rs.db.add_material({.name = "one_pass", .passes = {{base, k.color(multi_base)}}});
    if (!two || !one) return (!two ? two : one).err();
    auto mesh = rs.db.add_mesh(quad, std::span(&*two, 1));
    if (!mesh) return mesh.err();
    rs.r.submit(instance(*mesh, at({-0.5f, 0.0f, -1.0f}, 0.8f)));
    rs.r.submit(instance(*mesh, at({0.5f, 0.0f, -1.0f}, 0.8f), *one));
    rs.world->clear_color = {0, 0, 0, 1};
    rs.world->camera.look_at({0, 0, 1}, {0, 0, 0});
    rs.world->camera.set_orthographic(-1, 1, -1, 1, 0.1f, 10.0f);
    if (status st = rs.r.render(); !st) return st.err();
    if (k.failed()) return k.read();
    if (rs.r.stats().draws != 3)
        return failure("the queue drew " + std::to_string(rs.r.stats().draws) + " draws; expected 2 passes + 1");
    return k.read();
}

}  // namespace

void add_pass_scenes(std::vector<conformance_scene>& out) {
    out.push_back({
        .name = "shadow_map",
        .what = "a shadow-map pass (depth-only target from a directional light) sampled with 3x3 PCF by the world; "
                "turned off, only the shadow lights up",
        .kind = scene_kind::shaded,
        .probes = {{column_of(-1.0f), row_of(0.0f), lit(ground_colour, 0.0f), 2, "the box's shadow on the ground"},
                   {column_of(-1.0f), row_of(1.5f), lit(ground_colour, 1.0f), 2, "the ground beside the shadow"},
                   {column_of(1.5f), row_of(0.0f), lit(ground_colour, 1.0f), 2, "the ground on the light's side"},
                   {column_of(0.5f), row_of(0.0f), lit(box_colour, 1.0f), 2, "the box's lit top"}},
        .draw = draw_shadow_map,
    });
    const image_rgba8 src = post_source();
    out.push_back({
        .name = "post",
        .what = "a post-process pass: the world in an off-screen target, glow (threshold, 5x5 blur) and tone map onto "
                "the frame, every pixel within 2/255 of a CPU reference",
        .kind = scene_kind::shaded,
        .probes = {{40, 40, post_reference(src, 40, 40), 1, "the white square: glow, rolled off at white"},
                   {16, 16, post_reference(src, 16, 16), 1, "the grey square: tone-mapped, too dark to glow"},
                   {29, 40, post_reference(src, 29, 40), 1, "the glow's halo left of the white square"},
                   {60, 4, {0, 0, 0, 255}, 0, "black stays black"}},
        .draw = draw_post,
    });
    out.push_back({
        .name = "textured",
        .what = "an OBJ whose MTL map_Kd names a PNG beside it, loaded with stb_image, sampled nearest",
        .probes = textured_probes(),
        .draw = draw_textured,
    });
    out.push_back({
        .name = "translucent",
        .what = "a translucent quad submitted before the opaque one behind it is drawn after it, blended over it",
        .kind = scene_kind::shaded,
        .probes = {{28, 32, to_rgba8({0.5f, 0.5f, 0.0f, 1.0f}), 2, "glass over the red quad"},
                   {8, 32, to_rgba8({0.0f, 0.5f, 0.0f, 1.0f}), 2, "glass over the clear"},
                   {52, 32, {255, 0, 0, 255}, 0, "the red quad alone"}},
        .draw = draw_translucent_after_opaque,
    });
    out.push_back({
        .name = "multi_pass",
        .what = "a two-pass material (opaque base, then half-white at equal depth) beside a one-pass one",
        .kind = scene_kind::shaded,
        .probes = {{16, 32, to_rgba8(glm::vec4(0.5f * glm::vec3(1.0f) + 0.5f * glm::vec3(multi_base), 1.0f)), 2,
                    "both passes, in order"},
                   {48, 32, to_rgba8(multi_base), 0, "the one-pass material"},
                   {32, 2, {0, 0, 0, 255}, 0, "the clear"}},
        .draw = draw_multi_pass,
    });
}

}  // namespace pace::conformance
