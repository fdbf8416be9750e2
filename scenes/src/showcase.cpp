#include "pace/scenes/showcase.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pace/frame/instance.hpp"
#include "pace/assets/mesh_normals.hpp"

namespace pace::pacemark {

namespace {

constexpr float ambient = 0.3f;
const glm::vec3 default_light{-0.45f, -1.0f, -0.3f};
const glm::vec4 glass_colour{0.55f, 0.80f, 1.00f, 0.45f};
const glm::vec4 coat_colour{1.0f, 1.0f, 1.0f, 0.35f};
const glm::vec4 ground_colour{1.0f, 1.0f, 1.0f, 1.0f};

// Area-weighted vertex normals for a mesh that has none, and zero uvs where it has none, so
// every crowd mesh has the attributes the shadowed program reads.
void complete_attributes(mesh_data& m) {
    fill_normals(m);
    if (m.uvs.size() != m.positions.size()) m.uvs.assign(m.positions.size(), glm::vec2(0.0f));
}

// A 64x64 two-tone check of 8x8 squares for the ground, repeated over it.
std::vector<std::uint8_t> ground_check() {
    std::vector<std::uint8_t> texels(64 * 64 * 4);
    for (std::uint32_t y = 0; y < 64; ++y)
        for (std::uint32_t x = 0; x < 64; ++x) {
            const bool light = ((x / 8) + (y / 8)) % 2 == 0;
            std::uint8_t* t = &texels[(y * 64 + x) * 4];
            t[0] = light ? 120 : 96, t[1] = light ? 140 : 112, t[2] = light ? 104 : 84, t[3] = 255;
        }
    return texels;
}

}  // namespace

config::renderer_config showcase_config() {
    config::renderer_config c;
    c.targets.push_back({.name = "scene", .scale = 1.0f});
    c.passes.push_back({.type = config::pass_type::shadow_map, .name = "shadow_map", .size = 2048u});
    // The sky first: it clears depth and covers every pixel, so the world clears nothing. Below
    // the horizon the sky takes a haze near the ground's colour, so the far edge blends in.
    c.passes.push_back({.type = config::pass_type::sky_box, .name = "sky", .target = "scene",
                        .zenith = glm::vec4(0.22f, 0.40f, 0.80f, 1.0f), .horizon = glm::vec4(0.78f, 0.86f, 0.94f, 1.0f),
                        .ground = glm::vec4(0.50f, 0.55f, 0.50f, 1.0f)});
    c.passes.push_back({.type = config::pass_type::world, .name = "world", .target = "scene", .clear_flags = 0u});
    c.passes.push_back({.type = config::pass_type::debug_bounds, .name = "debug_bounds", .enabled = false, .target = "scene"});
    c.passes.push_back({.type = config::pass_type::post, .name = "post", .source = "scene"});
    c.passes.push_back({.type = config::pass_type::hud, .name = "hud"});
    return c;
}

result<std::unique_ptr<showcase>> showcase::create(backend& b, scene_database& db, renderer& r, const options& o,
                                                   mesh_data crowd, const glm::mat4& fit,
                                                   const config::renderer_config& cfg) {
    std::unique_ptr<showcase> s(new showcase(b, db, r, o));
    s->side_ = std::max(1u, std::uint32_t(std::ceil(std::sqrt(double(o.instances)))));
    complete_attributes(crowd);
    if (status st = s->build_fixed(crowd); !st) return st.err();
    auto l = s->build(cfg);
    if (!l) return l.err();
    // The materials take the first configuration's passes; apply() replaces their parameters.
    for (std::size_t i = 0; i < s->materials_.size(); ++i) {
        auto m = db.add_material({.name = "showcase." + std::to_string(i), .passes = l->material_passes[i],
                                  .translucent = s->materials_[i].glass});
        if (!m) {
            s->release(*l);
            return m.err();
        }
        s->materials_[i].material = *m;
    }
    // materials_: the crowd's own (one per mesh material), their coated twins, then glass and
    // ground. The coated crowd is a second mesh of the same geometry with the twins, so its
    // instances batch by face as the plain ones do (an override for all faces would sort one
    // material's faces by depth, interleaved, and break every batch).
    const std::size_t own = (s->materials_.size() - 2) / 2;
    std::vector<material_handle> plain, coated;
    for (const submesh_data& sm : crowd.submeshes) {
        plain.push_back(s->materials_[sm.material].material);
        coated.push_back(s->materials_[own + sm.material].material);
    }
    auto mesh = db.add_mesh(crowd, plain);
    if (!mesh) return s->release(*l), result<std::unique_ptr<showcase>>(mesh.err());
    auto coated_mesh = db.add_mesh(crowd, coated);
    if (!coated_mesh) return s->release(*l), result<std::unique_ptr<showcase>>(coated_mesh.err());
    const material_handle glass = s->materials_[2 * own].material, ground_material = s->materials_[2 * own + 1].material;
    // The crowd on a square grid two units apart, standing on the ground (y = 0).
    const float half = float(s->side_ - 1);
    for (std::uint32_t i = 0; i < o.instances; ++i) {
        const glm::mat4 t = glm::translate(glm::mat4(1.0f), glm::vec3(2.0f * float(i % s->side_) - half, 0.5f,
                                                                     2.0f * float(i / s->side_) - half)) * fit;
        // Glass is drawn back to front, one draw per face and instance: a few, not a crowd.
        if (i % 29 == 14) r.submit(instance(*mesh, t, glass));
        else if (i % 5 == 1) r.submit(instance(*coated_mesh, t));
        else r.submit(instance(*mesh, t));
    }
    // The ground: one quad facing up (counter-clockwise seen from above), reaching past the crowd,
    // its check repeating every 8 units.
    const float g = half + 12.0f;
    mesh_data ground{.name = "ground"};
    ground.positions = {{-g, 0, -g}, {-g, 0, g}, {g, 0, g}, {g, 0, -g}};
    ground.normals.assign(4, {0, 1, 0});
    const float repeat = g / 4.0f;
    ground.uvs = {{0, 0}, {0, repeat}, {repeat, repeat}, {repeat, 0}};
    ground.indices = {0, 1, 2, 0, 2, 3};
    ground.submeshes = {{0, 6, 0}};
    auto ground_mesh = db.add_mesh(ground, std::span(&ground_material, 1));
    if (!ground_mesh) return s->release(*l), result<std::unique_ptr<showcase>>(ground_mesh.err());
    r.submit(instance(*ground_mesh, glm::mat4(1.0f)));
    s->now_ = std::move(*l);
    for (std::unique_ptr<render_pass>& p : s->now_.built.passes) r.add_pass(std::move(p));
    s->now_.built.passes.clear();
    s->set_frame(0);
    return s;
}

showcase::~showcase() {
    // The renderer's passes are this configuration's; they go with it.
    for (std::unique_ptr<render_pass>& p : renderer_.take_passes()) p.reset();
    release(now_);
    // The materials stay in the database (its meshes use them) and go with it.
    for (pipeline_handle p : {shadowed_, glass_, coat_, depth_})
        if (p.valid()) (void)backend_.destroy(p);
    if (coat_parameters_.valid()) (void)backend_.destroy(coat_parameters_);
    for (texture_handle t : textures_) (void)backend_.destroy(t);
    for (texture_handle t : {white_, ground_texture_})
        if (t.valid()) (void)backend_.destroy(t);
}

status showcase::build_fixed(const mesh_data& crowd) {
    const std::uint8_t white[4] = {255, 255, 255, 255};
    auto w = backend_.create_texture({.name = "showcase.white", .width = 1, .height = 1,
                                      .pixels = std::as_bytes(std::span(white))});
    if (!w) return w.err();
    white_ = *w;
    const std::vector<std::uint8_t> check = ground_check();
    auto gt = backend_.create_texture({.name = "showcase.ground", .width = 64, .height = 64, .generate_mipmaps = true,
                                       .pixels = std::as_bytes(std::span(check))});
    if (!gt) return gt.err();
    ground_texture_ = *gt;
    // The crowd's materials, textured where the MTL names a map_Kd (or a glTF brought its image).
    for (const material_data& md : crowd.materials) {
        texture_handle t = white_;
        if (md.diffuse_image || !md.diffuse_texture.empty()) {
            auto picture = md.diffuse_image ? result<image_rgba8>(*md.diffuse_image) : read_png(md.diffuse_texture);
            if (!picture) return picture.err();
            auto made = backend_.create_texture({.name = md.diffuse_texture, .width = picture->width, .height = picture->height,
                                                 .generate_mipmaps = true, .pixels = std::as_bytes(std::span(picture->pixels))});
            if (!made) return made.err();
            textures_.push_back(*made);
            t = *made;
        }
        materials_.push_back({.colour = md.diffuse, .texture = t});
    }
    const std::size_t own = materials_.size();
    for (std::size_t i = 0; i < own; ++i) {
        surface twin = materials_[i];
        twin.coated = true;
        materials_.push_back(twin);
    }
    materials_.push_back({.colour = glass_colour, .texture = white_, .glass = true});
    materials_.push_back({.colour = ground_colour, .texture = ground_texture_});

    const vertex_format format = interleaved_format(crowd);
    const vertex_format positions = format.with_only({vertex_semantic::position});
    const std::pair<pipeline_handle*, pipeline_desc> pipelines[] = {
        {&shadowed_, {.name = "showcase.shadowed", .program = "shadowed", .format = format}},
        {&glass_, {.name = "showcase.glass", .program = "shadowed", .format = format, .depth_write = false,
                   .blend = blend_mode::alpha}},
        // The coat: a second pass over the base at its own depth, blended.
        {&coat_, {.name = "showcase.coat", .program = "flat_color", .format = positions, .depth_write = false,
                  .depth_compare = compare_op::less_equal, .blend = blend_mode::alpha}},
        {&depth_, {.name = "showcase.depth", .program = "depth_only", .format = positions,
                   .instance_inputs = instance_input::transform}},
    };
    for (const auto& [handle, desc] : pipelines) {
        auto p = backend_.create_pipeline(desc);
        if (!p) return p.err();
        *handle = *p;
    }
    parameter_block_desc coat{.name = "showcase.coat"};
    coat.set_constants(coat_colour);
    auto cp = backend_.create_parameter_block(coat);
    if (!cp) return cp.err();
    coat_parameters_ = *cp;
    return {};
}

status showcase::build_materials(layout& l) {
    const std::size_t ground = materials_.size() - 1;
    for (std::size_t i = 0; i < materials_.size(); ++i) {
        const surface& s = materials_[i];
        const sampler_desc sampler{.filter = texture_filter::linear_mipmap, .repeat = true};
        const std::string name = "showcase.material." + std::to_string(i);
        const parameter_block_desc d =
            l.built.shadow ? l.built.shadow->receiver_parameters(name, s.colour, ambient, s.texture, sampler)
                     : shadow_map_pass::unshadowed_parameters(name, -default_light, s.colour, ambient, s.texture, sampler);
        auto block = backend_.create_parameter_block(d);
        if (!block) return block.err();
        l.parameters.push_back(*block);
        std::vector<material_pass> passes{{s.glass ? glass_ : shadowed_, *block}};
        if (s.coated) passes.push_back({coat_, coat_parameters_});
        // Glass and the ground cast no shadow: they have no "shadow" pass.
        if (!s.glass && i != ground) passes.push_back({depth_, {}, material_context::shadow});
        l.material_passes.push_back(std::move(passes));
    }
    return {};
}

result<showcase::layout> showcase::build(const config::renderer_config& cfg) {
    auto built = build_passes(backend_, cfg,
                              {.width = options_.width, .height = options_.height, .name_prefix = "showcase.",
                               .light_direction = default_light, .light_extent = float(side_) + 4.0f});
    if (!built) return built.err();
    layout l{.built = std::move(*built)};
    if (status st = build_materials(l); !st) {
        release(l);
        return st.err();
    }
    return l;
}

void showcase::release(layout& l) {
    pace::release(backend_, l.built);
    for (parameter_block_handle p : l.parameters) (void)backend_.destroy(p);
    l = layout{};
}

status showcase::apply(const config::renderer_config& cfg) {
    auto next = build(cfg);
    if (!next) return next.err();
    for (std::size_t i = 0; i < materials_.size(); ++i)
        if (status st = db_.set_passes(materials_[i].material, next->material_passes[i]); !st) {
            // Only a broken invariant gets here (the contexts are the showcase's own): undo.
            for (std::size_t k = 0; k < i; ++k) (void)db_.set_passes(materials_[k].material, now_.material_passes[k]);
            release(*next);
            return st;
        }
    next->built.world->camera = now_.built.world->camera;
    // Frames in flight may still read the old targets and parameters.
    (void)backend_.finish();
    now_.built.passes = renderer_.take_passes();
    release(now_);
    now_ = std::move(*next);
    for (std::unique_ptr<render_pass>& p : now_.built.passes) renderer_.add_pass(std::move(p));
    now_.built.passes.clear();
    return {};
}

bool showcase::toggle(std::string_view name) {
    for (std::size_t i = 0; i < renderer_.pass_count(); ++i)
        if (render_pass* p = renderer_.pass(i); p->name() == name) {
            p->enabled = !p->enabled;
            return true;
        }
    return false;
}

void showcase::set_frame(std::uint64_t frame) {
    camera& cam = now_.built.world->camera;
    // Circling the crowd at a quarter degree a frame, above it, looking at its middle.
    const double yaw = glm::radians(0.25 * double(frame));
    const float r = 1.1f * float(side_) + 6.0f;
    const glm::vec3 eye{float(std::sin(yaw)) * r, 0.35f * r + 2.0f, float(std::cos(yaw)) * r};
    cam.look_at(eye, glm::vec3(0.0f, 0.0f, 0.0f), {0.0f, 1.0f, 0.0f});
    cam.set_perspective(glm::radians(60.0f), float(options_.width) / float(options_.height), 0.5f, 8.0f * r);
    if (!now_.built.hud) return;
    // The figures of the frame before: this one is not drawn yet.
    const frame_stats& st = renderer_.stats();
    const double ms = renderer_.profiler().last_frame()[std::size_t(stage::frame)];
    char text[256];
    const int n = std::snprintf(text, sizeof text, "PACE showcase   frame %llu\n%u visible of %u   %u draws",
                                static_cast<unsigned long long>(frame), now_.built.world->stats().visible_transforms,
                                options_.instances, st.draws);
    if (ms > 0 && n > 0 && std::size_t(n) < sizeof text)  // no figure before the first timed frame
        std::snprintf(text + n, sizeof text - std::size_t(n), "   %.2f ms CPU", ms);
    std::string lines = text;
    if (!hud_note_.empty()) lines += "\n" + hud_note_;
    overlay_pass& hud = *now_.built.hud;
    hud.clear();
    const glm::vec2 size = overlay_pass::text_size(lines, 2.0f);
    hud_panel_ = {8.0f, 8.0f, 8.0f + 16.0f + size.x, 8.0f + 12.0f + size.y};
    hud.add_rect({hud_panel_.x, hud_panel_.y}, {hud_panel_.z, hud_panel_.w}, {0, 0, 0, 140});
    hud.add_text({16, 14}, lines, {255, 255, 255, 255}, 2.0f);
}

}  // namespace pace::pacemark
