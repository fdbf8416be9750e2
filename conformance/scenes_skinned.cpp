// Scenes of skinned instances (animation_bake.hpp, shaders/pace.glsl's pace_skin_matrix): the
// two-joint column of tests/support/skinned_column.hpp bent at known times, several clips in one
// draw, its shadow, and a textured glTF.
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "pace/assets/animation_bake.hpp"
#include "pace/assets/gltf_export.hpp"
#include "pace/assets/gltf_import.hpp"
#include "pace/frame/instance.hpp"
#include "pace/frame/instance_set.hpp"
#include "pace/passes/shadow_map_pass.hpp"
#include "renderer_scene.hpp"
#include "scene.hpp"
#include "skinned_column.hpp"  // tests/support

namespace pace::conformance {

namespace {

result<image_rgba8> failure(std::string message) { return make_error(log_code::invalid_argument, std::move(message)); }

// The column's palette as a texture, destroyed with the scene.
struct palette_texture {
    explicit palette_texture(backend& b, const animated_model& m) : b_(b) {
        auto p = bake_palette(m.skeleton, m.clips);
        if (p) {
            auto t = b.create_texture(p->texture("conformance.palette"));
            if (t) handle = *t;
        }
    }
    ~palette_texture() {
        (void)b_.finish();
        if (handle.valid()) (void)b_.destroy(handle);
    }
    std::vector<texture_binding> bindings() const { return {{handle, {.filter = texture_filter::nearest, .repeat = false}}}; }
    backend& b_;
    texture_handle handle;
};

// Orthographic over x in [-2, 2], y in [-0.5, 3.5]: 16 pixels a unit.
std::uint32_t px(float x) { return std::uint32_t((x + 2.0f) * 16.0f); }
std::uint32_t py(float y) { return std::uint32_t((y + 0.5f) * 16.0f); }

struct column_instance {
    glm::vec3 position;
    float scale;
    std::uint32_t tint;
    instance_animation animation;
};

// Columns drawn flat (skinned_flat_color, white times each instance's tint) through one
// instance set, the renderer's clock at `time`.
result<image_rgba8> draw_columns(scene_kit& k, std::span<const column_instance> columns, double time, std::uint32_t draws) {
    const animated_model column = test::make_column();
    palette_texture palette(k.get_backend(), column);
    if (!palette.handle.valid()) return failure("the column's palette could not be made");
    renderer_scene rs(k);
    const pipeline_handle p = k.pipeline(
        {.name = "conformance.skinned", .program = "skinned_flat_color",
         .format = interleaved_format(column.mesh).with_only({vertex_semantic::position, vertex_semantic::joints, vertex_semantic::weights}),
         .instance_inputs = instance_input::all, .cull = cull_mode::none});
    auto white = rs.db.add_material({.name = "white", .passes = {{p, k.color({1, 1, 1, 1}, palette.bindings())}}});
    if (!white) return white.err();
    auto mesh = rs.db.add_mesh(column.mesh, std::span(&*white, 1));
    if (!mesh) return mesh.err();
    auto set = instance_set::create(rs.db, {.levels = {{.mesh = *mesh}}});
    if (!set) return set.err();
    set->lod = false;
    for (const column_instance& c : columns)
        set->add({.position = c.position, .scale = c.scale, .tint = c.tint, .animation = c.animation});
    rs.r.submit(*set);
    rs.r.set_time(time);
    rs.world->clear_color = {0, 0, 0, 1};
    rs.world->camera.look_at({0, 0, 5}, {0, 0, 0});
    rs.world->camera.set_orthographic(-2, 2, -0.5f, 3.5f, 0.1f, 10.0f);
    if (status st = rs.r.render(); !st) return st.err();
    if (!k.failed() && rs.r.stats().draws != draws)
        return failure(std::to_string(columns.size()) + " columns drew " + std::to_string(rs.r.stats().draws) +
                       " batches; expected " + std::to_string(draws));
    return k.read();
}

constexpr rgba8 red{255, 0, 0, 255}, green{0, 255, 0, 255}, blue{0, 0, 255, 255}, yellow{255, 255, 0, 255};
constexpr rgba8 black{0, 0, 0, 255};
constexpr std::uint32_t packed(rgba8 c) {
    return std::uint32_t(c.r) | std::uint32_t(c.g) << 8 | std::uint32_t(c.b) << 16 | std::uint32_t(c.a) << 24;
}

// ---- skinned_shadow --------------------------------------------------------------------------
// The column bent right (its tip at x = +1) over a ground quad, lit along (-1, -1, 0), seen from
// straight above (16 pixels a unit, screen x = world x, row 0 at z = +2): a point (x, y) shades
// the ground at x - y, so the bent column's shadow ends at x = -1.15 where a straight one's
// reaches -2.15. The ground, light and pixel mapping are the shadow_map scene's (renderer_scene.hpp).

result<image_rgba8> draw_skinned_shadow(scene_kit& k) {
    const animated_model column = test::make_column();
    palette_texture palette(k.get_backend(), column);
    if (!palette.handle.valid()) return failure("the column's palette could not be made");
    auto made = shadow_map_pass::create(k.get_backend(), 256, {.direction = {-1, -1, 0}, .centre = {0, 0, 0}, .extent = 3});
    if (!made) return made.err();
    shadow_map_pass& shadow = **made;
    renderer_scene rs(k, std::move(*made));
    const mesh_data ground = ground_quad(2.0f);
    const pipeline_handle receive = k.pipeline({.name = "conformance.shadowed", .program = "shadowed",
                                                .format = interleaved_format(ground), .cull = cull_mode::none});
    const vertex_format format = interleaved_format(column.mesh);
    const pipeline_handle lambert = k.pipeline(
        {.name = "conformance.skinned_lambert", .program = "skinned_lambert",
         .format = format.with_only({vertex_semantic::position, vertex_semantic::normal, vertex_semantic::joints, vertex_semantic::weights}),
         .instance_inputs = instance_input::all, .cull = cull_mode::none});
    const pipeline_handle cast = k.pipeline(
        {.name = "conformance.skinned_depth", .program = "skinned_depth_only",
         .format = format.with_only({vertex_semantic::position, vertex_semantic::joints, vertex_semantic::weights}),
         .instance_inputs = instance_input::transform | instance_input::animation, .cull = cull_mode::none});
    const std::uint8_t white[4] = {255, 255, 255, 255};
    const texture_handle base = k.texture(1, 1, white, false);
    const parameter_block_desc receiver = shadow.receiver_parameters("ground", ground_colour, shadow_ambient, base);
    auto ground_material = rs.db.add_material({.name = "ground", .passes = {{receive, k.constants(std::span(receiver.constants), receiver.textures)}}});
    const glm::vec4 lit[2] = {{0.9f, 0.3f, 0.2f, 1.0f}, {0.0f, 0.0f, 1.0f, 0.4f}};
    auto column_material = rs.db.add_material(
        {.name = "column",
         .passes = {{lambert, k.constants(std::as_bytes(std::span(lit)), palette.bindings())},
                    {cast, k.constants({}, palette.bindings()), material_context::shadow}}});
    if (!ground_material) return ground_material.err();
    if (!column_material) return column_material.err();
    auto ground_mesh = rs.db.add_mesh(ground, std::span(&*ground_material, 1));
    auto column_mesh = rs.db.add_mesh(column.mesh, std::span(&*column_material, 1));
    if (!ground_mesh) return ground_mesh.err();
    if (!column_mesh) return column_mesh.err();
    auto set = instance_set::create(rs.db, {.levels = {{.mesh = *column_mesh}}});
    if (!set) return set.err();
    set->lod = false;
    set->add({.animation = {.clip = 1}});  // bend_right, at the renderer's clock
    rs.r.submit(instance(*ground_mesh, glm::mat4(1.0f)));
    rs.r.submit(*set);
    rs.world->clear_color = {0, 0, 0, 1};
    rs.world->camera.look_at({0, 5, 0}, {0, 0, 0}, {0, 0, -1});
    rs.world->camera.set_orthographic(-2, 2, -2, 2, 0.1f, 10.0f);
    rs.r.set_time(1.0);  // bent
    if (status st = rs.r.render(); !st) return st.err();
    if (k.failed()) return k.read();
    auto bent = k.read();
    if (!bent) return bent;
    // Straight (t = 0), the shadow reaches further: the pose is what casts it.
    rs.r.set_time(0.0);
    if (status st = rs.r.render(); !st) return st.err();
    auto straight = k.read();
    if (!straight) return straight;
    if (!(straight->at(column_of(-1.6f), row_of(0.0f)) == bent->at(column_of(-1.6f), row_of(0.0f)))) return bent;
    return failure("the straight column's shadow at x = -1.6 equals the bent one's: the shadow pass did not pose it");
}

// ---- gltf_textured -----------------------------------------------------------------------------
// A quad from a glTF file whose material's baseColorTexture is a 2x2 PNG beside it (red, green
// over blue, white as the picture shows it): glTF's texture coordinates run down the image, so
// the picture stands upright on the quad, red at its top left.
result<image_rgba8> draw_gltf_textured(scene_kit& k) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "pace_conformance_gltf";
    std::filesystem::create_directories(dir);
    const image_rgba8 picture{2, 2, {0, 0, 255, 255, 255, 255, 255, 255, 255, 0, 0, 255, 0, 255, 0, 255}};  // bottom row first
    if (status st = write_png(picture, dir / "checker.png"); !st) return st.err();
    animated_model quad;
    quad.mesh = unit_quad();
    for (glm::vec3& p : quad.mesh.positions) p *= 3.0f;  // [-1.5, 1.5]
    quad.mesh.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    quad.mesh.materials[0].diffuse = glm::vec4(1.0f);
    auto bytes = export_gltf(quad, false);
    if (!bytes) return bytes.err();
    nlohmann::json j = nlohmann::json::parse(std::string(reinterpret_cast<const char*>(bytes->data()), bytes->size()));
    j["images"] = {{{"uri", "checker.png"}}};
    j["samplers"] = {{{"magFilter", 9728}, {"minFilter", 9728}}};
    j["textures"] = {{{"source", 0}, {"sampler", 0}}};
    j["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
    {
        std::ofstream f(dir / "quad.gltf");
        f << j.dump();
    }
    auto model = import_gltf(dir / "quad.gltf");
    std::filesystem::remove_all(dir);
    if (!model) return model.err();
    const material_data& md = model->mesh.materials[0];
    if (!md.diffuse_image) return failure("the glTF's material came without its texture");
    renderer_scene rs(k);
    const texture_handle texture = k.texture(md.diffuse_image->width, md.diffuse_image->height, md.diffuse_image->pixels, false);
    const pipeline_handle p = k.pipeline({.name = "conformance.gltf_textured", .program = "textured",
                                          .format = interleaved_format(model->mesh).with_only({vertex_semantic::position, vertex_semantic::uv}),
                                          .cull = cull_mode::none});
    auto material = rs.db.add_material(
        {.name = "textured", .passes = {{p, k.color(md.diffuse, {{texture, {.filter = texture_filter::nearest, .repeat = false}}})}}});
    if (!material) return material.err();
    auto mesh = rs.db.add_mesh(model->mesh, std::span(&*material, 1));
    if (!mesh) return mesh.err();
    rs.r.submit(instance(*mesh, glm::mat4(1.0f)));
    rs.world->clear_color = {0, 0, 0, 1};
    rs.world->camera.look_at({0, 0, 5}, {0, 0, 0});
    rs.world->camera.set_orthographic(-2, 2, -2, 2, 0.1f, 10.0f);
    if (status st = rs.r.render(); !st) return st.err();
    return k.read();
}

}  // namespace

void add_skinned_scenes(std::vector<conformance_scene>& out) {
    out.push_back({
        .name = "skinned_bend",
        .what = "a two-joint column skinned from its palette, bent 90 degrees at t = 1 s of its clip by the renderer's "
                "clock: the tip lands at x = -1, where the straight column's tip was is empty",
        .probes = {{px(-0.9f), py(1.0f), {255, 128, 0, 255}, 0, "the bent tip, at x = -0.9"},
                   {px(0.0f), py(0.5f), {255, 128, 0, 255}, 0, "the base, unbent"},
                   {px(0.0f), py(1.8f), black, 0, "where the straight column's tip would be"}},
        .instance_sets = true,
        .draw = [](scene_kit& k) {
            const column_instance c{{0, 0, 0}, 1.0f, packed({255, 128, 0, 255}), {.clip = 0, .start = 0.0f, .speed = 1.0f}};
            return draw_columns(k, std::span(&c, 1), 1.0, 1);
        },
    });
    out.push_back({
        .name = "skinned_loop",
        .what = "the column at clip times 0.5 s and 2.5 s of its 2-second looping clip (their own start times): the "
                "same 45-degree pose, pixel for pixel",
        .probes = {{px(-1.34f), py(0.94f), green, 0, "the left column's tip, bent 45 degrees"},
                   {px(0.66f), py(0.94f), green, 0, "the right column's tip, the same pose two seconds later"},
                   {px(-1.0f), py(1.1f), black, 0, "where the left column's straight tip would be"}},
        .instance_sets = true,
        .draw = [](scene_kit& k) -> result<image_rgba8> {
            const column_instance c[2] = {{{-1, 0, 0}, 0.6f, packed(green), {.start = 0.5f, .speed = 1.0f}},
                                          {{1, 0, 0}, 0.6f, packed(green), {.start = 2.5f, .speed = 1.0f}}};
            auto img = draw_columns(k, c, 0.0, 1);
            if (!img || k.failed()) return img;
            for (std::uint32_t y = 0; y < 64; ++y)
                for (std::uint32_t x = 0; x < 32; ++x)
                    if (!(img->at(x, y) == img->at(x + 32, y)))
                        return failure("the columns at 0.5 s and 2.5 s differ at (" + std::to_string(x) + ", " + std::to_string(y) + ")");
            return img;
        },
    });
    out.push_back({
        .name = "skinned_four_clips",
        .what = "four instances of one skinned mesh playing four clips (bend left, bend right, straight, lean) in one "
                "instanced draw, each its own tint",
        .probes = {{px(-1.36f), py(0.45f), red, 0, "bend_left's tip"},
                   {px(1.36f), py(0.45f), green, 0, "bend_right's tip"},
                   {px(-1.0f), py(2.6f), blue, 0, "straight's tip"},
                   {px(0.49f), py(2.31f), yellow, 0, "lean's upper column, 45 degrees over"},
                   {px(1.0f), py(2.6f), black, 0, "where lean's tip would stand"},
                   {px(-1.0f), py(0.85f), black, 0, "where bend_left's tip would stand"}},
        .instance_sets = true,
        .draw = [](scene_kit& k) {
            const column_instance c[4] = {{{-1, 0, 0}, 0.45f, packed(red), {.clip = 0}},
                                          {{1, 0, 0}, 0.45f, packed(green), {.clip = 1}},
                                          {{-1, 1.8f, 0}, 0.45f, packed(blue), {.clip = 2}},
                                          {{1, 1.8f, 0}, 0.45f, packed(yellow), {.clip = 3}}};
            return draw_columns(k, c, 1.0, 1);
        },
    });
    out.push_back({
        .name = "skinned_shadow",
        .what = "the column bent right casts its posed shadow through the shadow-map pass (skinned_depth_only): the "
                "shadow ends at x = -1.15, not at -2.15 where the straight column's reaches",
        .kind = scene_kind::shaded,
        .probes = {{column_of(-1.6f), row_of(0.0f), lit(ground_colour, 1.0f), 2, "past the bent column's shadow: lit"},
                   {column_of(-0.6f), row_of(0.0f), lit(ground_colour, 0.0f), 2, "in the bent column's shadow"},
                   {column_of(-1.6f), row_of(1.5f), lit(ground_colour, 1.0f), 2, "away from the column: lit"}},
        .instance_sets = true,
        .draw = draw_skinned_shadow,
    });
    // The quad spans [-1.5, 1.5] of [-2, 2]: pixels 8 to 56, each texel 24 pixels.
    out.push_back({
        .name = "gltf_textured",
        .what = "a quad from a glTF whose baseColorTexture is a PNG beside it: the picture upright (glTF's v runs down "
                "the image), red at the top left",
        .probes = {{20, 44, red, 0, "top left: red"},
                   {44, 44, green, 0, "top right: green"},
                   {20, 20, blue, 0, "bottom left: blue"},
                   {44, 20, {255, 255, 255, 255}, 0, "bottom right: white"},
                   {2, 2, black, 0, "outside the quad"}},
        .draw = draw_gltf_textured,
    });
}

}  // namespace pace::conformance
