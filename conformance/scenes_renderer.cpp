// Scenes drawn through the renderer: the submission list, culling, the 64-bit sort key, batching
// and encoding decide what the backend gets, so these test Pace as well as the backends.
#include <algorithm>
#include <memory>
#include <numeric>
#include <optional>

#include "pace/passes/default_pass.hpp"
#include "pace/frame/instance.hpp"
#include "pace/assets/obj_import.hpp"
#include "pace/passes/debug_bounds_pass.hpp"
#include "pace/passes/overlay_pass.hpp"
#include "pace/passes/sky_box_pass.hpp"
#include "pace/frame/renderer.hpp"
#include "pace/frame/scene_database.hpp"
#include "pace/scenes/pacemark_scene.hpp"
#include "renderer_scene.hpp"
#include "scene.hpp"

#ifndef PACE_CONFORMANCE_DATA_DIR
#error "PACE_CONFORMANCE_DATA_DIR must name conformance/data"
#endif

namespace pace::conformance {

namespace {

const rgba8 pacemark_clear = {26, 26, 26, 255};  // 0.1 of 255, rounded

result<image_rgba8> draw_pacemark(scene_kit& k, std::uint32_t instances, std::uint64_t frame,
                                  std::uint32_t expected_visible) {
    auto s = pacemark::scene::create(k.get_backend(), {.instances = instances, .width = k.width(), .height = k.height()});
    if (!s) return s.err();
    renderer& r = (*s)->renderer();
    r.set_culling(k.culling());
    r.set_occlusion(k.occlusion());
    (*s)->set_frame(frame);
    // With occlusion culling, three frames of the same view: the first draws all late, the second
    // all early, and the third hides what the second found hidden.
    for (int f = 0; f < (k.occlusion() ? 3 : 1); ++f)
        if (status st = r.render(); !st) return st.err();
    auto drawn = drawn_instances(r, k);
    if (!drawn) return drawn.err();
    const std::uint32_t visible = *drawn + k.occluded();  // in the frustum: drawn, or hidden by occlusion
    if (expected_visible && visible != expected_visible)
        return make_error(log_code::invalid_argument, "culling kept " + std::to_string(visible) +
                                                          " instances, expected " + std::to_string(expected_visible));
    return k.read();
}


glm::vec4 palette(std::uint32_t i) {  // 128 distinct colours: 8 reds x 4 greens x 4 blues
    return {float(i % 8) / 7.0f, float((i / 8) % 4) / 3.0f, float(i / 32) / 3.0f, 1.0f};
}

// The material of grid cell `cell` in materials_128: a permutation, so neighbours differ and the
// submission order (below) is not the material order.
std::uint32_t material_of_cell(std::uint32_t cell) { return (cell * 37u) % 128u; }


result<image_rgba8> draw_materials(scene_kit& k) {
    renderer_scene rs(k);
    const mesh_data quad = unit_quad();
    const pipeline_handle p = k.pipeline({.name = "conformance.materials", .program = "flat_color",
                                          .format = interleaved_format(quad), .cull = cull_mode::back});
    std::vector<material_handle> materials;
    for (std::uint32_t i = 0; i < 128; ++i) {
        auto m = rs.db.add_material({.name = std::string("m").append(std::to_string(i)), .passes = {{p, k.color(palette(i))}}});
        if (!m) return m.err();
        materials.push_back(*m);
    }
    auto mesh = rs.db.add_mesh(quad, std::span(materials.data(), 1));
    if (!mesh) return mesh.err();
    // 16 x 8 cells of 8x8 pixels, submitted in a scrambled order.
    for (std::uint32_t n = 0; n < 128; ++n) {
        const std::uint32_t cell = (n * 53u + 11u) % 128u;
        const glm::vec3 at{float(cell % 16) + 0.5f, float(cell / 16) + 0.5f, 0.0f};
        rs.r.submit(instance(*mesh, glm::translate(glm::mat4(1.0f), at) * glm::scale(glm::mat4(1.0f), glm::vec3(0.75f)),
                             materials[material_of_cell(cell)]));
    }
    rs.world->clear_color = {0, 0, 0, 1};
    rs.world->camera.look_at({0, 0, 1}, {0, 0, 0});
    rs.world->camera.set_orthographic(0, 16, 0, 8, 0.1f, 10.0f);
    if (status st = rs.r.render(); !st) return st.err();
    if (k.failed()) return k.read();
    // (With GPU culling the device, not the queue, knows the jobs a draw draws.)
    if (rs.r.stats().draws != 128 || (k.culling() == culling_mode::cpu && rs.r.stats().jobs != 128))
        return make_error(log_code::invalid_argument, std::string("the queue drew ")
                                                          .append(std::to_string(rs.r.stats().draws))
                                                          .append(" batches of ")
                                                          .append(std::to_string(rs.r.stats().jobs))
                                                          .append(" jobs; expected 128 materials, one batch each"));
    // 128 batches make two ranges of 64: on Vulkan, two secondaries recorded side by side. (With
    // GPU culling, 128 indirect draws outside the ranges.)
    if (const std::uint32_t ranges = rs.r.last_stream().counts().of(command_type::begin_range);
        ranges != (k.culling() == culling_mode::cpu ? 2u : 0u))
        return make_error(log_code::invalid_argument,
                          std::string("the queue encoded ").append(std::to_string(ranges)).append(" draw ranges; expected 2"));
    return k.read();
}

std::vector<probe> material_probes() {
    std::vector<probe> out;
    for (std::uint32_t cell : {0u, 15u, 53u, 100u, 127u}) {
        const std::uint32_t x = (cell % 16) * 8 + 4, y = (cell / 16) * 8 + 4;
        out.push_back({x, y, to_rgba8(palette(material_of_cell(cell))), 0, "cell " + std::to_string(cell)});
    }
    out.push_back({0, 0, {0, 0, 0, 255}, 0, "gap between cells"});
    return out;
}

// An opaque blue backdrop and three half-transparent quads submitted front to back; the queue
// must draw them back to front, after the opaque one.
result<image_rgba8> draw_translucent(scene_kit& k) {
    renderer_scene rs(k);
    const mesh_data quad = unit_quad();
    const auto [opaque, blended] = make_glass_pipelines(k);
    auto backdrop = rs.db.add_material({.name = "backdrop", .passes = {{opaque, k.color({0, 0, 1, 1})}}});
    if (!backdrop) return backdrop.err();
    auto mesh = rs.db.add_mesh(quad, std::span(&*backdrop, 1));
    if (!mesh) return mesh.err();
    struct layer {
        glm::vec4 color;
        glm::vec2 centre;
        float z;
    };
    const layer layers[3] = {{{1, 0, 0, 0.5f}, {-0.2f, -0.2f}, -1.0f},   // nearest, submitted first
                             {{0, 1, 0, 0.5f}, {0.0f, 0.0f}, -2.0f},
                             {{1, 1, 1, 0.5f}, {0.2f, 0.2f}, -3.0f}};  // farthest
    for (const layer& l : layers) {
        auto m = rs.db.add_material({.name = "glass", .passes = {{blended, k.color(l.color)}}, .translucent = true});
        if (!m) return m.err();
        rs.r.submit(instance(*mesh, glm::translate(glm::mat4(1.0f), glm::vec3(l.centre, l.z)) *
                                        glm::scale(glm::mat4(1.0f), glm::vec3(1.2f)), *m));
    }
    rs.r.submit(instance(*mesh, glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -5)) * glm::scale(glm::mat4(1.0f), glm::vec3(2.0f))));
    rs.world->clear_color = {0, 0, 0, 1};
    rs.world->camera.look_at({0, 0, 1}, {0, 0, 0});
    rs.world->camera.set_orthographic(-1, 1, -1, 1, 0.1f, 20.0f);
    if (status st = rs.r.render(); !st) return st.err();
    return k.read();
}

// The world of the pass scenes: one green quad (cull none) placed by `at` on a dark blue clear,
// seen straight on through an orthographic camera spanning -half..half.
status add_green_quad(renderer_scene& rs, scene_kit& k, const glm::mat4& at, float half) {
    const mesh_data quad = unit_quad();
    const pipeline_handle p = k.pipeline({.name = "conformance.world", .program = "flat_color",
                                          .format = interleaved_format(quad), .cull = cull_mode::none});
    auto green = rs.db.add_material({.name = "green", .passes = {{p, k.color({0, 1, 0, 1})}}});
    if (!green) return green.err();
    auto mesh = rs.db.add_mesh(quad, std::span(&*green, 1));
    if (!mesh) return mesh.err();
    rs.r.submit(instance(*mesh, at));
    rs.world->clear_color = {0, 0, 0.5f, 1};
    rs.world->camera.look_at({0, 0, 5}, {0, 0, 0});
    rs.world->camera.set_orthographic(-half, half, -half, half, 0.1f, 20.0f);
    return {};
}

// The overlay pass over a world: a half-transparent panel with text and an opaque bar, in
// pixels from the top-left, with no depth test, over a green quad the world pass drew nearer.
result<image_rgba8> draw_hud(scene_kit& k) {
    renderer_scene rs(k);
    if (status st = add_green_quad(rs, k, glm::scale(glm::mat4(1.0f), glm::vec3(1.5f)), 1.0f); !st) return st.err();
    auto hud = overlay_pass::create(k.get_backend());
    if (!hud) return hud.err();
    overlay_pass& o = **hud;
    o.add_rect({2, 2}, {62, 22}, {0, 0, 0, 128});       // panel, top left: half-transparent black
    o.add_text({4, 4}, "PACE", {255, 255, 255, 255}, 2.0f);
    o.add_rect({2, 56}, {62, 62}, {255, 0, 0, 255});    // bar along the bottom
    rs.r.add_pass(std::move(*hud));
    if (status st = rs.r.render(); !st) return st.err();
    return k.read();
}

// The sky box scene's camera: looking along +x and a little up, from `eye`.
camera sky_camera(glm::vec3 eye) {
    camera c;
    c.look_at(eye, eye + glm::vec3(1.0f, 0.3f, 0.2f));
    c.set_perspective(glm::radians(90.0f), 1.0f, 0.5f, 50.0f);
    return c;
}

// What the sky program gives at a pixel (memory order: row 0 is NDC y = -1): the ray's
// direction decides between ground, and horizon to zenith.
rgba8 expected_sky(std::uint32_t x, std::uint32_t row) {
    const sky_box_pass::colors c;
    const camera cam = sky_camera({0, 0, 0});
    const glm::vec4 ndc{(float(x) + 0.5f) / 32.0f - 1.0f, (float(row) + 0.5f) / 32.0f - 1.0f, 1.0f, 1.0f};
    const glm::vec4 p = glm::inverse(cam.rotation_only().view_projection()) * ndc;
    const float up = glm::normalize(glm::vec3(p) / p.w).y;
    return to_rgba8(up >= 0.0f ? glm::mix(c.horizon, c.zenith, up) : c.ground);
}

// The sky box pass alone, drawn from two places with the same orientation: the pictures must be
// the same (the sky takes the view's rotation only).
result<image_rgba8> draw_sky_box(scene_kit& k) {
    camera far_away = sky_camera({900, -40, 300});
    camera at_origin = sky_camera({0, 0, 0});
    std::optional<image_rgba8> first;
    for (const camera* cam : {&far_away, &at_origin}) {
        renderer_scene rs(k);
        auto sky = sky_box_pass::create(k.get_backend(), *cam);
        if (!sky) return sky.err();
        rs.world->enabled = false;  // the sky alone
        rs.r.add_pass(std::move(*sky));
        if (status st = rs.r.render(); !st) return st.err();
        auto img = k.read();
        if (!img) return img.err();
        if (!first) first = std::move(*img);
        else if (img->pixels != first->pixels)
            return make_error(log_code::invalid_argument, "the sky moved with the camera: it must take the view's rotation only");
    }
    return *first;
}

// The debug pass over a world quad: the quad's bounding sphere (radius sqrt(1/2) around its
// centre) as a wire cube, whose front edges pass the depth test over the quad.
result<image_rgba8> draw_debug_bounds(scene_kit& k) {
    renderer_scene rs(k);
    if (status st = add_green_quad(rs, k, glm::mat4(1.0f), 2.0f); !st) return st.err();
    auto debug = debug_bounds_pass::create(k.get_backend(), rs.world->camera, {1, 1, 0, 1});
    if (!debug) return debug.err();
    debug_bounds_pass& d = **debug;
    rs.r.add_pass(std::move(*debug));
    if (status st = rs.r.render(); !st) return st.err();
    if (d.boxes() != 1)
        return make_error(log_code::invalid_argument, "the debug pass drew " + std::to_string(d.boxes()) + " boxes; expected 1");
    return k.read();
}

// Blending c over d with alpha 0.5, in order.
rgba8 blend_over_blue(std::initializer_list<glm::vec3> back_to_front) {
    glm::vec3 c{0, 0, 1};
    for (const glm::vec3& s : back_to_front) c = 0.5f * s + 0.5f * c;
    return to_rgba8(glm::vec4(c, 1.0f));
}

result<image_rgba8> draw_lambert(scene_kit& k) {
    auto data = import_obj(std::string(PACE_CONFORMANCE_DATA_DIR) + "/sphere.obj");
    if (!data) return data.err();
    renderer_scene rs(k);
    const pipeline_handle p = k.pipeline({.name = "conformance.lambert", .program = "lambert",
                                          .format = interleaved_format(*data), .cull = cull_mode::back});
    const glm::vec4 constants[2] = {{0.9f, 0.6f, 0.3f, 1.0f}, glm::vec4(glm::normalize(glm::vec3(0.3f, 0.5f, 1.0f)), 0.2f)};
    auto m = rs.db.add_material({.name = "lambert", .passes = {{p, k.constants(std::as_bytes(std::span(constants)))}}});
    if (!m) return m.err();
    auto mesh = rs.db.add_mesh(*data, std::span(&*m, 1));
    if (!mesh) return mesh.err();
    rs.r.submit(instance(*mesh, glm::mat4(1.0f)));
    rs.world->clear_color = {0.1f, 0.1f, 0.1f, 1.0f};
    rs.world->camera.look_at({0, 0, 3}, {0, 0, 0});
    rs.world->camera.set_perspective(glm::radians(45.0f), 1.0f, 0.5f, 10.0f);
    if (status st = rs.r.render(); !st) return st.err();
    return k.read();
}

}  // namespace

void add_renderer_scenes(std::vector<conformance_scene>& out) {
    const std::vector<probe> frame0_probes = {
        {160, 90, pacemark_clear, 0, "the gap between columns the camera looks along"},
        {32, 176, to_rgba8(pacemark::face_color(2)), 0, "-Y faces above the horizon"},
        {32, 3, to_rgba8(pacemark::face_color(3)), 0, "+Y faces below the horizon"},
    };
    out.push_back({
        .name = "pacemark_frame0",
        .what = "Pacemark, 8,000 instances, frame 0 (932 visible)",
        .width = 320,
        .height = 180,
        .probes = frame0_probes,
        .occlusion = true,
        .draw = [](scene_kit& k) { return draw_pacemark(k, 8000, 0, 932); },
    });
    out.push_back({
        .name = "pacemark_frame90",
        .what = "Pacemark, 8,000 instances, frame 90: the camera turned 45 degrees",
        .width = 320,
        .height = 180,
        .occlusion = true,
        .draw = [](scene_kit& k) { return draw_pacemark(k, 8000, 90, 0); },
    });
    out.push_back({
        .name = "pacemark_100k",
        .what = "Pacemark, 100,000 instances, frame 30",
        .width = 320,
        .height = 180,
        .draw = [](scene_kit& k) { return draw_pacemark(k, 100000, 30, 0); },
    });
    out.push_back({
        .name = "pacemark_1280",
        .what = "Pacemark at 1280x720, frame 104 (where the fill rule once broke a tie on a shared edge differently)",
        .width = 1280,
        .height = 720,
        .occlusion = true,
        .draw = [](scene_kit& k) { return draw_pacemark(k, 8000, 104, 0); },
    });
    out.push_back({
        .name = "materials_128",
        .what = "128 materials in one pass, submitted scrambled: sorted into 128 instanced draws in two draw ranges",
        .width = 128,
        .height = 64,
        .probes = material_probes(),
        .draw = draw_materials,
    });
    out.push_back({
        .name = "sky_box",
        .what = "the sky box pass: the view's rotation only (the same picture from two places), horizon to zenith, ground below",
        .kind = scene_kind::shaded,
        .probes = {{32, 60, expected_sky(32, 60), 2, "high up: towards the zenith"},
                   {32, 20, expected_sky(32, 20), 2, "just above the horizon"},
                   {5, 2, expected_sky(5, 2), 1, "below the horizon: the ground"},
                   {60, 40, expected_sky(60, 40), 2, "to the right, above the horizon"}},
        .draw = draw_sky_box,
    });
    out.push_back({
        .name = "debug_bounds",
        .what = "the debug pass: an instance's bounding sphere as a wire cube, depth-tested over the world",
        // Large enough that the four corner pixels stay under the edge rule's 0.01%.
        .width = 256,
        .height = 256,
        .edge_rule = "line ends: GL's diamond-exit rule leaves out a line's last pixel and Vulkan's lines keep it, "
                     "so the box's four corners may be drawn by one backend and not the other",
        // 64 pixels a unit, the sphere's radius 0.707: the cube's edges at 128 -+ 45.25 pixels.
        .probes = {{128, 128, {0, 255, 0, 255}, 0, "the quad inside the box"},
                   {82, 128, {255, 255, 0, 255}, 0, "the box's left edge"},
                   {173, 128, {255, 255, 0, 255}, 0, "the box's right edge"},
                   {128, 82, {255, 255, 0, 255}, 0, "the box's bottom edge"},
                   {10, 10, {0, 0, 128, 255}, 1, "the clear colour outside"}},
        .draw = draw_debug_bounds,
    });
    out.push_back({
        .name = "hud",
        .what = "the overlay pass: text and panels in pixels from the top-left, blended over the world with no depth test",
        // Memory order: row 0 is the bottom of the picture, so pixel-space y = 63 - row.
        .probes = {{32, 63 - 59, {255, 0, 0, 255}, 0, "the opaque bar at the bottom"},
                   {32, 32, {0, 255, 0, 255}, 0, "the world, uncovered"},
                   {50, 63 - 20, {0, 128, 0, 255}, 1, "the panel: black at half alpha over green"},
                   {1, 1, {0, 0, 128, 255}, 1, "the world's clear colour"}},
        .draw = draw_hud,
    });
    out.push_back({
        .name = "translucent_sorted",
        .what = "three half-transparent quads submitted front to back are blended back to front over an opaque one",
        .kind = scene_kind::shaded,
        .probes = {{32, 32, blend_over_blue({{1, 1, 1}, {0, 1, 0}, {1, 0, 0}}), 2, "all three, back to front"},
                   {8, 8, blend_over_blue({{1, 0, 0}}), 2, "the near red one only"},
                   {56, 56, blend_over_blue({{1, 1, 1}}), 2, "the far white one only"},
                   {1, 62, {0, 0, 255, 255}, 0, "the opaque backdrop"}},
        .draw = draw_translucent,
    });
    out.push_back({
        .name = "obj_lambert",
        .what = "an OBJ sphere with vertex normals under a directional light (Lambert, ambient 0.2)",
        .kind = scene_kind::shaded,
        .width = 96,
        .height = 96,
        .probes = {{62, 71, to_rgba8({0.9f, 0.6f, 0.3f, 1.0f}), 3, "normal towards the light: full diffuse"},
                   {48, 48, to_rgba8({0.9f * 0.8911f, 0.6f * 0.8911f, 0.3f * 0.8911f, 1.0f}), 3,
                    "normal towards the camera: 0.2 + 0.8 n.l"},
                   {2, 2, pacemark_clear, 0, "background"}},
        .draw = draw_lambert,
    });
}

}  // namespace pace::conformance
