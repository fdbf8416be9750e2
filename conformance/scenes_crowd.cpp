// Scenes of crowds drawn from instance sets: per-instance tints, LOD levels picked from the
// projected size, impostors, and a frame of the crowd scene.
#include "pace/assets/impostor_bake.hpp"
#include "pace/frame/instance_set.hpp"
#include "pace/scenes/pacemark_scene.hpp"
#include "renderer_scene.hpp"
#include "scene.hpp"

namespace pace::conformance {

namespace {

// Four quads of one mesh and one white material, each with its own tint: one instanced draw,
// each quad exactly its tint.
constexpr rgba8 tints[4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {128, 64, 192, 255}};

std::uint32_t packed(rgba8 c) {
    return std::uint32_t(c.r) | std::uint32_t(c.g) << 8 | std::uint32_t(c.b) << 16 | std::uint32_t(c.a) << 24;
}

result<image_rgba8> draw_tints(scene_kit& k) {
    renderer_scene rs(k);
    const mesh_data quad = unit_quad();
    const pipeline_handle p = k.pipeline({.name = "conformance.tinted", .program = "flat_color",
                                          .format = interleaved_format(quad), .cull = cull_mode::back});
    auto white = rs.db.add_material({.name = "white", .passes = {{p, k.color({1, 1, 1, 1})}}});
    if (!white) return white.err();
    auto mesh = rs.db.add_mesh(quad, std::span(&*white, 1));
    if (!mesh) return mesh.err();
    auto set = instance_set::create(rs.db, {.levels = {{.mesh = *mesh}}});
    if (!set) return set.err();
    for (int i = 0; i < 4; ++i)
        set->add({.position = {float(i % 2) - 0.5f, float(i / 2) - 0.5f, 0.0f}, .scale = 0.8f, .tint = packed(tints[i])});
    rs.r.submit(*set);
    rs.world->clear_color = {0, 0, 0, 1};
    rs.world->camera.look_at({0, 0, 1}, {0, 0, 0});
    rs.world->camera.set_orthographic(-1, 1, -1, 1, 0.1f, 10.0f);
    if (status st = rs.r.render(); !st) return st.err();
    if (!k.failed() && rs.r.stats().draws != 1)
        return make_error(log_code::invalid_argument, "four tints drew " + std::to_string(rs.r.stats().draws) +
                                                          " batches; expected one");
    return k.read();
}

// Three instances of a three-level model at distances that give levels 0, 1 and 2; each
// level is a quad with its own colour. The quad's sphere (radius 0.707) at 90 degrees in 64
// pixels covers 45.25 / distance pixels: at 2.33, 4 and 9.33 units (from the eye to
// (-1.2, 0, -2), (0, 0, -4) and (4.8, 0, -8)) that is 19.4, 11.3 and 4.85 pixels, so
// thresholds 16 and 8 give levels 0, 1 and 2.
constexpr glm::vec4 level_colors[3] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};

result<image_rgba8> draw_lod_levels(scene_kit& k) {
    renderer_scene rs(k);
    const mesh_data quad = unit_quad();
    const pipeline_handle p = k.pipeline({.name = "conformance.levels", .program = "flat_color",
                                          .format = interleaved_format(quad), .cull = cull_mode::back});
    crowd_model model{.hysteresis = 0.1f};
    const float starts[3] = {16.0f, 8.0f, 0.0f};
    for (int l = 0; l < 3; ++l) {
        auto m = rs.db.add_material({.name = "level" + std::to_string(l), .passes = {{p, k.color(level_colors[l])}}});
        if (!m) return m.err();
        auto mesh = rs.db.add_mesh(quad, std::span(&*m, 1));
        if (!mesh) return mesh.err();
        model.levels.push_back({.mesh = *mesh, .min_pixels = starts[l]});
    }
    auto set = instance_set::create(rs.db, model);
    if (!set) return set.err();
    // Normalized x -0.6, 0 and 0.6 at distances 2, 4 and 8.
    for (auto [x_ndc, distance] : {std::pair{-0.6f, 2.0f}, std::pair{0.0f, 4.0f}, std::pair{0.6f, 8.0f}})
        set->add({.position = {x_ndc * distance, 0.0f, -distance}});
    rs.r.submit(*set);
    rs.world->clear_color = {0, 0, 0, 1};
    rs.world->camera.look_at({0, 0, 0}, {0, 0, -1});
    rs.world->camera.set_perspective(glm::radians(90.0f), 1.0f, 0.1f, 20.0f);
    if (status st = rs.r.render(); !st) return st.err();
    auto drawn = drawn_levels(rs.r);
    if (!drawn) return drawn.err();
    const auto& levels = *drawn;
    if (!k.failed() && (levels[0] != 1 || levels[1] != 1 || levels[2] != 1))
        return make_error(log_code::invalid_argument, "levels drawn: " + std::to_string(levels[0]) + ", " +
                                                          std::to_string(levels[1]) + ", " + std::to_string(levels[2]) +
                                                          "; expected one instance at each");
    return k.read();
}

// The shaded box's impostor (eight views) seen from `azimuth` degrees, framed as the bake
// framed it (orthographic, the quad filling the view), lit as lambert lights the box.
const glm::vec3 impostor_light = glm::normalize(glm::vec3(0.3f, 0.5f, 1.0f));
constexpr float impostor_ambient = 0.25f;

result<image_rgba8> draw_impostor(scene_kit& k, float azimuth) {
    const mesh_data box = pacemark::make_shaded_box();
    auto atlas = impostor_atlas::bake(k.get_backend(), box, {.views = 8, .tile_width = 64, .tile_height = 64});
    if (!atlas) return atlas.err();
    return draw_impostor_view(k, *atlas, atlas->parameters(impostor_light, impostor_ambient), azimuth);
}

// The crowd among buildings (the occluders of occlusion culling): 2,000 agents, frame 30; three
// frames of it with occlusion culling (the first draws all late, the second all early, the
// third hides what the second found hidden).
result<image_rgba8> draw_crowd_buildings(scene_kit& k) {
    auto s = pacemark::scene::create(k.get_backend(), {.instances = 2000, .width = k.width(), .height = k.height(),
                                                       .crowd_scene = true, .buildings = 3});
    if (!s) return s.err();
    renderer& r = (*s)->renderer();
    r.set_culling(k.culling());
    r.set_occlusion(k.occlusion());
    for (std::uint64_t f = 0; f <= 30; ++f) (*s)->set_frame(f);
    for (int f = 0; f < (k.occlusion() ? 3 : 1); ++f)
        if (status st = r.render(); !st) return st.err();
    auto drawn = drawn_instances(r, k);
    if (!drawn) return drawn.err();
    return k.read();
}

rgba8 lit(glm::vec3 color, glm::vec3 normal) {
    const float light = impostor_ambient + (1.0f - impostor_ambient) * std::max(glm::dot(normal, impostor_light), 0.0f);
    return to_rgba8(glm::vec4(color * light, 1.0f));
}

// A frame of the crowd scene: 400 agents, frame 30, its LOD levels and impostors.
result<image_rgba8> draw_crowd(scene_kit& k) {
    auto s = pacemark::scene::create(k.get_backend(), {.instances = 400, .width = k.width(), .height = k.height(),
                                                       .crowd_scene = true});
    if (!s) return s.err();
    renderer& r = (*s)->renderer();
    r.set_culling(k.culling());
    for (std::uint64_t f = 0; f <= 30; ++f) (*s)->set_frame(f);
    if (status st = r.render(); !st) return st.err();
    k.note_renderer();
    k.note_gpu_sets(r.stats().gpu_sets);
    auto drawn = drawn_levels(r);
    if (!drawn) return drawn.err();
    const auto& levels = *drawn;
    if (!k.failed() && (levels[0] == 0 || levels[2] == 0))
        return make_error(log_code::invalid_argument, "the crowd frame drew no agent at level 0 or no impostor");
    return k.read();
}

}  // namespace

void add_crowd_scenes(std::vector<conformance_scene>& out) {
    std::vector<probe> tint_probes;
    for (int i = 0; i < 4; ++i)
        tint_probes.push_back({std::uint32_t(16 + 32 * (i % 2)), std::uint32_t(16 + 32 * (i / 2)), tints[i], 0,
                               "the quad tinted " + std::to_string(i)});
    tint_probes.push_back({32, 32, {0, 0, 0, 255}, 0, "between the quads"});
    out.push_back({
        .name = "instance_tint",
        .what = "four instances of one mesh and one white material, each with its own tint: one draw, each quad its tint exactly",
        .probes = tint_probes,
        .instance_sets = true,
        .draw = draw_tints,
    });
    out.push_back({
        .name = "lod_levels",
        .what = "an instance set's LOD levels picked from the projected size: 19.4, 11.3 and 4.85 pixels across give levels 0, 1 and 2 (red, green, blue)",
        // Pixel x = (ndc + 1) * 32: -0.6 -> 12.8, 0 -> 32, 0.6 -> 51.2 (the far quad is 5.7 pixels wide).
        .probes = {{12, 32, to_rgba8(level_colors[0]), 0, "2 units away: level 0"},
                   {32, 32, to_rgba8(level_colors[1]), 0, "4 units away: level 1"},
                   {51, 32, to_rgba8(level_colors[2]), 0, "8 units away: level 2"},
                   {32, 60, {0, 0, 0, 255}, 0, "the clear colour"}},
        .instance_sets = true,
        .draw = draw_lod_levels,
    });
    out.push_back({
        .name = "impostor_front",
        .what = "the shaded box's impostor (eight views, albedo and normal atlases) seen from the front: the +Z face, lit",
        .kind = scene_kind::shaded,
        .probes = {{32, 32, lit({0.2f, 0.9f, 0.2f}, {0, 0, 1}), 3, "the +Z face, lit by the atlas's normal"},
                   {1, 1, to_rgba8(glm::vec4(0.1f, 0.1f, 0.1f, 1.0f)), 0, "outside the box: not drawn"}},
        .draw = [](scene_kit& k) { return draw_impostor(k, 0.0f); },
    });
    out.push_back({
        .name = "impostor_side",
        .what = "the same impostor seen from 90 degrees (+X): the atlas's third view, the +X face",
        .kind = scene_kind::shaded,
        .probes = {{32, 32, lit({0.9f, 0.2f, 0.9f}, {1, 0, 0}), 3, "the +X face, lit by the atlas's normal"},
                   {1, 1, to_rgba8(glm::vec4(0.1f, 0.1f, 0.1f, 1.0f)), 0, "outside the box: not drawn"}},
        .draw = [](scene_kit& k) { return draw_impostor(k, 90.0f); },
    });
    out.push_back({
        .name = "crowd_frame",
        .what = "the crowd scene, 400 agents at frame 30: walking, tinted, in two variants, LOD levels and impostors",
        .kind = scene_kind::shaded,
        .width = 160,
        .height = 90,
        .instance_sets = true,
        .draw = draw_crowd,
    });
    out.push_back({
        .name = "crowd_buildings",
        .what = "the crowd scene, 2,000 agents at frame 30 among a 3 x 3 grid of buildings that hide many of them",
        .kind = scene_kind::shaded,
        .width = 160,
        .height = 90,
        .instance_sets = true,
        .occlusion = true,
        .draw = draw_crowd_buildings,
    });
}

}  // namespace pace::conformance
