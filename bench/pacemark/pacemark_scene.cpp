#include "pacemark_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "pace/clear_pass.hpp"
#include "pace/debug_bounds_pass.hpp"
#include "pace/instance.hpp"
#include "pace/obj_import.hpp"

namespace pace::pacemark {

namespace {

constexpr glm::vec4 face_colors[6] = {
    {0.9f, 0.2f, 0.2f, 1.0f},  // -Z
    {0.2f, 0.9f, 0.2f, 1.0f},  // +Z
    {0.2f, 0.2f, 0.9f, 1.0f},  // -Y
    {0.9f, 0.9f, 0.2f, 1.0f},  // +Y
    {0.2f, 0.9f, 0.9f, 1.0f},  // -X
    {0.9f, 0.2f, 0.9f, 1.0f},  // +X
};

}  // namespace

glm::vec4 face_color(std::uint32_t face) { return face_colors[face % 6]; }

mesh_data make_box() {
    mesh_data m;
    m.name = "box";
    // Vertex v has x = bit 0, y = bit 1, z = bit 2 (0 -> -0.5, 1 -> +0.5).
    for (int v = 0; v < 8; ++v)
        m.positions.emplace_back((v & 1) ? 0.5f : -0.5f, (v & 2) ? 0.5f : -0.5f, (v & 4) ? 0.5f : -0.5f);
    // Each face as a quad a, b, c, d counter-clockwise seen from outside.
    const std::uint32_t quads[6][4] = {
        {0, 2, 3, 1},  // -Z (seen from -Z: x runs right to left)
        {4, 5, 7, 6},  // +Z
        {0, 1, 5, 4},  // -Y
        {2, 6, 7, 3},  // +Y
        {0, 4, 6, 2},  // -X
        {1, 3, 7, 5},  // +X
    };
    static const char* names[6] = {"face_-z", "face_+z", "face_-y", "face_+y", "face_-x", "face_+x"};
    for (std::uint32_t f = 0; f < 6; ++f) {
        const std::uint32_t* q = quads[f];
        m.submeshes.push_back({static_cast<std::uint32_t>(m.indices.size()), 6, f});
        m.indices.insert(m.indices.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
        m.materials.push_back({names[f], face_colors[f], {}});
    }
    return m;
}

mesh_data make_shaded_box() {
    const mesh_data flat = make_box();
    mesh_data m;
    m.name = "shaded_box";
    m.materials = flat.materials;
    // Four vertices per face, so each carries its face's normal and the uv square's corners.
    const glm::vec2 corners[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (const submesh_data& sm : flat.submeshes) {
        const std::uint32_t base = static_cast<std::uint32_t>(m.positions.size());
        const std::uint32_t* tri = &flat.indices[sm.first_index];
        const std::uint32_t quad[4] = {tri[0], tri[1], tri[2], tri[5]};
        const glm::vec3 a = flat.positions[quad[0]], b = flat.positions[quad[1]], c = flat.positions[quad[2]];
        const glm::vec3 normal = glm::normalize(glm::cross(b - a, c - a));
        for (int k = 0; k < 4; ++k) {
            m.positions.push_back(flat.positions[quad[k]]);
            m.normals.push_back(normal);
            m.uvs.push_back(corners[k]);
        }
        m.submeshes.push_back({static_cast<std::uint32_t>(m.indices.size()), 6, sm.material});
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    return m;
}

std::uint32_t grid_side(std::uint32_t n) {
    auto s = static_cast<std::uint32_t>(std::cbrt(double(n)));
    while (std::uint64_t(s) * s * s < n) ++s;
    while (s > 1 && std::uint64_t(s - 1) * (s - 1) * (s - 1) >= n) --s;
    return std::max(s, 1u);
}

glm::vec3 cell_center(std::uint32_t i, std::uint32_t side) {
    const glm::vec3 cell{float(i % side), float((i / side) % side), float(i / (side * side))};
    return 2.0f * (cell - glm::vec3(float(side - 1) * 0.5f));
}

glm::vec3 view_direction(std::uint64_t frame) {
    const double yaw = glm::radians(0.5 * double(frame));
    return {float(-std::sin(yaw)), 0.0f, float(-std::cos(yaw))};
}

result<std::unique_ptr<scene>> scene::create(backend& b, const scene_config& config) {
    std::unique_ptr<scene> s(new scene(b));
    if (status st = s->build(config); !st) return st.err();
    return s;
}

scene::~scene() {
    renderer_.reset();
    db_.reset();
    for (parameter_block_handle p : parameters_) (void)backend_.destroy(p);
    if (ground_colour_.valid()) (void)backend_.destroy(ground_colour_);
    for (render_target_handle t : targets_) (void)backend_.destroy(t);
    if (pipeline_.valid()) (void)backend_.destroy(pipeline_);
}

status scene::build(const scene_config& config) {
    config_ = config;
    if (config.instances == 0) return make_error(log_code::invalid_argument, "pacemark: 0 instances");
    mesh_data data;
    glm::mat4 fit{1.0f};  // places the mesh in a unit cell
    if (config.mesh_path.empty()) {
        data = make_box();
    } else {
        auto imported = import_obj(config.mesh_path);
        if (!imported) return imported.err();
        data = std::move(*imported);
        glm::vec3 lo(INFINITY), hi(-INFINITY);
        for (const glm::vec3& p : data.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
        const float extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, 1e-6f});
        fit = glm::scale(glm::mat4(1.0f), glm::vec3(1.0f / extent)) * glm::translate(glm::mat4(1.0f), -(lo + hi) * 0.5f);
    }

    auto pipeline = backend_.create_pipeline({.name = "pacemark.flat",
                                              .program = "flat_color",
                                              .format = interleaved_format(data),
                                              .cull = cull_mode::back,
                                              .depth_test = true,
                                              .depth_write = true,
                                              .depth_compare = compare_op::less});
    if (!pipeline) return pipeline.err();
    pipeline_ = *pipeline;

    db_ = std::make_unique<scene_database>(backend_);
    std::vector<material_handle> materials;
    for (const material_data& md : data.materials) {
        parameter_block_desc pd{.name = "pacemark." + md.name};
        pd.set_constants(md.diffuse);
        auto params = backend_.create_parameter_block(pd);
        if (!params) return params.err();
        parameters_.push_back(*params);
        auto mat = db_->add_material({.name = md.name, .passes = {{*pipeline, *params}}, .translucent = md.diffuse.a < 1.0f});
        if (!mat) return mat.err();
        materials.push_back(*mat);
    }
    std::vector<material_handle> per_submesh;
    for (const submesh_data& sm : data.submeshes) per_submesh.push_back(materials[sm.material]);
    auto mesh = db_->add_mesh(data, per_submesh);
    if (!mesh) return mesh.err();
    triangles_per_instance_ = static_cast<std::uint32_t>(data.indices.size() / 3);

    renderer_ = std::make_unique<pace::renderer>(backend_, *db_, config.width, config.height);
    side_ = grid_side(config.instances);
    auto world = std::make_unique<default_pass>("world");
    world->clear_color = {0.1f, 0.1f, 0.1f, 1.0f};
    world->clear_depth = 1.0f;
    world_ = world.get();
    if (config.showcase) {
        if (status st = build_showcase(*pipeline, *mesh, fit); !st) return st;
        if (status st = add_configured_passes(config.passes ? *config.passes : showcase_config(), std::move(world)); !st)
            return st;
    } else {
        renderer_->add_pass(std::move(world));
        for (std::uint32_t i = 0; i < config.instances; ++i) {
            const glm::mat4 t = glm::translate(glm::mat4(1.0f), cell_center(i, side_)) * fit;
            renderer_->submit(instance(*mesh, t));
        }
    }
    set_frame(0);
    return {};
}

config::renderer_config showcase_config() {
    config::renderer_config c;
    // The sky first: it clears depth and covers every pixel, so the world clears nothing. Below
    // the horizon the sky takes a haze near the ground's colour, so the far edge blends in.
    c.passes.push_back({.type = config::pass_type::sky_box, .name = "sky", .zenith = glm::vec4(0.22f, 0.40f, 0.80f, 1.0f),
                        .horizon = glm::vec4(0.78f, 0.86f, 0.94f, 1.0f), .ground = glm::vec4(0.50f, 0.55f, 0.50f, 1.0f)});
    c.passes.push_back({.type = config::pass_type::world, .name = "world", .clear_flags = 0u});
    c.passes.push_back({.type = config::pass_type::debug_bounds, .name = "debug_bounds", .enabled = false});
    c.passes.push_back({.type = config::pass_type::hud, .name = "hud"});
    return c;
}

status scene::add_configured_passes(const config::renderer_config& cfg, std::unique_ptr<default_pass> world) {
    std::map<std::string, render_target_handle> targets;
    for (const config::target_config& t : cfg.targets) {
        const std::uint32_t w = t.width ? t.width : std::max(1u, std::uint32_t(float(config_.width) * t.scale));
        const std::uint32_t h = t.height ? t.height : std::max(1u, std::uint32_t(float(config_.height) * t.scale));
        auto made = backend_.create_render_target({.name = "showcase." + t.name, .width = w, .height = h, .color_format = t.format});
        if (!made) return made.err();
        targets_.push_back(*made);
        targets[t.name] = *made;
    }
    auto target_of = [&](const config::pass_config& p) { return p.target.empty() ? render_target_handle{} : targets[p.target]; };
    for (const config::pass_config& p : cfg.passes) {
        const std::string where = "pass '" + p.name + "' (line " + std::to_string(p.line) + ")";
        std::unique_ptr<render_pass> pass;
        switch (p.type) {
            case config::pass_type::sky_box: {
                const sky_box_pass::colors defaults;
                auto sky = sky_box_pass::create(backend_, world_->camera,
                                                {.zenith = p.zenith.value_or(defaults.zenith),
                                                 .horizon = p.horizon.value_or(defaults.horizon),
                                                 .ground = p.ground.value_or(defaults.ground)},
                                                p.name);
                if (!sky) return sky.err();
                (*sky)->target = target_of(p);
                if (p.clear_flags) (*sky)->clear_flags = *p.clear_flags;
                if (!sky_) sky_ = sky->get();
                pass = std::move(*sky);
                break;
            }
            case config::pass_type::world:
                if (!world)
                    return make_error(log_code::parse_error, where + ": the showcase has one world pass (the crowd's camera)");
                world->target = target_of(p);
                if (p.clear_flags) world->clear_flags = *p.clear_flags;
                if (p.clear_color) world->clear_color = *p.clear_color;
                pass = std::move(world);
                break;
            case config::pass_type::hud: {
                auto hud = overlay_pass::create(backend_, p.name);
                if (!hud) return hud.err();
                (*hud)->target = target_of(p);
                if (!hud_) hud_ = hud->get();
                pass = std::move(*hud);
                break;
            }
            case config::pass_type::debug_bounds: {
                auto debug = debug_bounds_pass::create(backend_, world_->camera,
                                                       p.color.value_or(debug_bounds_pass::default_color), p.name);
                if (!debug) return debug.err();
                (*debug)->target = target_of(p);
                if (!debug_) debug_ = debug->get();
                pass = std::move(*debug);
                break;
            }
            case config::pass_type::clear: {
                auto clear = std::make_unique<clear_pass>(p.name);
                clear->target = target_of(p);
                if (p.clear_flags) clear->clear_flags = *p.clear_flags;
                if (p.clear_color) clear->clear_color = *p.clear_color;
                pass = std::move(clear);
                break;
            }
        }
        pass->enabled = p.enabled;
        renderer_->add_pass(std::move(pass));
    }
    if (world) return make_error(log_code::parse_error, "the showcase's configuration needs a world pass (type \"world\")");
    return {};
}

status scene::build_showcase(pipeline_handle pipeline, mesh_handle mesh, const glm::mat4& fit) {
    // The crowd on a square grid two units apart, standing on the ground (y = 0).
    side_ = std::max(1u, std::uint32_t(std::ceil(std::sqrt(double(config_.instances)))));
    const float half = float(side_ - 1);
    for (std::uint32_t i = 0; i < config_.instances; ++i) {
        const glm::vec3 at{2.0f * float(i % side_) - half, 0.5f, 2.0f * float(i / side_) - half};
        renderer_->submit(instance(mesh, glm::translate(glm::mat4(1.0f), at) * fit));
    }
    parameter_block_desc pd{.name = "showcase.ground"};
    pd.set_constants(glm::vec4(0.35f, 0.42f, 0.30f, 1.0f));
    auto colour = backend_.create_parameter_block(pd);
    if (!colour) return colour.err();
    ground_colour_ = *colour;
    auto ground_material = db_->add_material({.name = "ground", .passes = {{pipeline, ground_colour_}}});
    if (!ground_material) return ground_material.err();
    // The ground: one quad facing up (counter-clockwise seen from above), reaching past the crowd.
    const float g = half + 12.0f;
    mesh_data ground{.name = "ground"};
    ground.positions = {{-g, 0, -g}, {-g, 0, g}, {g, 0, g}, {g, 0, -g}};
    ground.indices = {0, 1, 2, 0, 2, 3};
    ground.submeshes = {{0, 6, 0}};
    auto ground_mesh = db_->add_mesh(ground, std::span(&*ground_material, 1));
    if (!ground_mesh) return ground_mesh.err();
    renderer_->submit(instance(*ground_mesh, glm::mat4(1.0f)));
    return {};
}

void scene::set_frame(std::uint64_t frame) {
    camera& cam = world_->camera;
    if (config_.showcase) {
        // Circling the crowd at a quarter degree a frame, above it, looking at its middle.
        const double yaw = glm::radians(0.25 * double(frame));
        const float r = 1.1f * float(side_) + 6.0f;
        const glm::vec3 eye{float(std::sin(yaw)) * r, 0.35f * r + 2.0f, float(std::cos(yaw)) * r};
        cam.look_at(eye, glm::vec3(0.0f, 0.0f, 0.0f), {0.0f, 1.0f, 0.0f});
        cam.set_perspective(glm::radians(60.0f), float(config_.width) / float(config_.height), 0.5f, 8.0f * r);
        update_hud(frame);
        return;
    }
    cam.look_at(glm::vec3(0.0f), view_direction(frame), {0.0f, 1.0f, 0.0f});
    cam.set_perspective(glm::radians(60.0f), float(config_.width) / float(config_.height), 0.1f, 4.0f * float(side_));
}

void scene::update_hud(std::uint64_t frame) {
    if (!hud_) return;
    // The figures of the frame before: this one is not drawn yet.
    const frame_stats& st = renderer_->stats();
    const double ms = renderer_->profiler().last_frame()[std::size_t(stage::frame)];
    char text[256];
    const int n = std::snprintf(text, sizeof text, "PACE showcase   frame %llu\n%u visible of %u   %u draws",
                                static_cast<unsigned long long>(frame), st.visible_instances, config_.instances, st.draws);
    if (ms > 0 && n > 0 && std::size_t(n) < sizeof text)  // no figure before the first timed frame
        std::snprintf(text + n, sizeof text - std::size_t(n), "   %.2f ms CPU", ms);
    hud_->clear();
    const glm::vec2 size = overlay_pass::text_size(text, 2.0f);
    hud_panel_ = {8.0f, 8.0f, 8.0f + 16.0f + size.x, 8.0f + 12.0f + size.y};
    hud_->add_rect({hud_panel_.x, hud_panel_.y}, {hud_panel_.z, hud_panel_.w}, {0, 0, 0, 140});
    hud_->add_text({16, 14}, text, {255, 255, 255, 255}, 2.0f);
}

}  // namespace pace::pacemark
