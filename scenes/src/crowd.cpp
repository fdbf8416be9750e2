#include "pace/scenes/crowd.hpp"

#include <cmath>
#include <numbers>

#include "pace/assets/animation_bake.hpp"
#include "pace/assets/impostor_bake.hpp"
#include "pace/frame/instance.hpp"
#include "pace/assets/lod_generate.hpp"
#include "pace/base/byte_mask.hpp"
#include "pace/base/parallel.hpp"
#include "pace/scenes/figure.hpp"
#include "pace/scenes/pacemark_scene.hpp"

#include "crowd_walkers.hpp"

namespace pace::pacemark {

namespace {

// Agents per square unit of ground: a dense crowd with room to walk.
constexpr float density = 0.2f;
// The palette the agents' tints come from (RGBA, r lowest): light, so the materials show.
constexpr std::uint32_t palette[8] = {0xff6060f0u, 0xff60c0f0u, 0xff60f0a0u, 0xfff0d060u,
                                      0xfff07080u, 0xffc0c0c0u, 0xff50a0ffu, 0xffa060f0u};

constexpr glm::vec4 suit_color{0.30f, 0.33f, 0.45f, 1.0f};  // the second variant's one material
constexpr std::uint32_t fade_steps = 8;  // a quarter of a second between walking and idling
static_assert(fade_steps > 0, "0 fade steps would say the crowd is not animated");

// A deterministic hash of the agent index (splitmix64), for its starting state.
std::uint64_t mix(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}
float unit(std::uint64_t bits) { return float(bits >> 40) / float(1u << 24); }  // [0, 1)

// The rotation about +Y that turns +Z (the figure's front) towards (dx, dz), a unit vector:
// half-angle formulas, no trigonometry.
glm::quat heading(float dx, float dz) {
    const float c = std::sqrt(std::max(0.0f, 0.5f * (1.0f + dz)));
    const float s = std::copysign(std::sqrt(std::max(0.0f, 0.5f * (1.0f - dz))), dx);
    return {c, 0.0f, s, 0.0f};
}

}  // namespace

result<std::unique_ptr<crowd>> crowd::create(backend& b, scene_database& db, renderer& r, const options& o,
                                             const animated_model& agent) {
    if (o.agents == 0) return make_error(log_code::invalid_argument, "crowd: 0 agents");
    std::unique_ptr<crowd> c(new crowd(b, db, r, o));
    if (status st = c->build(agent); !st) return st.err();
    return c;
}

crowd::crowd(backend& b, scene_database& db, renderer& r, const options& o)
    : backend_(b), db_(db), renderer_(r), options_(o) {}

crowd::~crowd() {
    pbr_.clear();  // their blocks bind the palette
    for (parameter_block_handle p : parameters_) (void)backend_.destroy(p);
    for (pipeline_handle p : pipelines_) (void)backend_.destroy(p);
    if (palette_.valid()) (void)backend_.destroy(palette_);
    if (morphs_.valid()) (void)backend_.destroy(morphs_);
}

status crowd::build(const animated_model& agent) {
    const mesh_data& figure = agent.mesh;
    if (figure.normals.size() != figure.positions.size())
        return make_error(log_code::invalid_argument, "crowd: the agent mesh '" + figure.name + "' needs a normal per vertex");
    // An animated agent: its clips baked into the palette its skinned programs read.
    const bool skinned = agent.skeleton.joint_count() > 0 && figure.joints.size() == figure.positions.size();
    animated_ = skinned && options_.animation;
    // With the points its poses reach, for its bounds; in the bind pose too, so that a crowd
    // with animation off culls and picks levels exactly as the animated one does.
    mesh_data posed = figure;
    const bool pbr = options_.metallic_roughness;
    if (pbr) prepare_for_pbr(posed);
    if (skinned) {
        auto palette = bake_palette(agent.skeleton, agent.clips, {.rate = options_.bake_rate});
        if (!palette) return make_error(palette.err().code, "crowd: " + palette.err().message);
        if (animated_) {
            auto texture = backend_.create_texture(palette->texture("crowd.palette"));
            if (!texture) return texture.err();
            palette_ = *texture;
        }
        const auto walk = agent.find_clip(options_.walk_clip), idle = agent.find_clip(options_.idle_clip);
        walk_ = std::uint16_t(walk.value_or(0));
        idle_ = std::uint16_t(idle.value_or(walk_));
        add_pose_points(posed, *palette);
    }
    const vertex_format format = interleaved_format(posed);
    auto lambert = backend_.create_pipeline(
        animated_ ? pipeline_desc{.name = "crowd.skinned_lambert", .program = "skinned_lambert",
                                  .format = format.with_only({vertex_semantic::position, vertex_semantic::normal,
                                                              vertex_semantic::joints, vertex_semantic::weights}),
                                  .instance_inputs = instance_input::all, .cull = cull_mode::back}
                  : pipeline_desc{.name = "crowd.lambert", .program = "lambert",
                                  .format = format.with_only({vertex_semantic::position, vertex_semantic::normal}),
                                  .cull = cull_mode::back});
    if (!lambert) return lambert.err();
    pipelines_.push_back(*lambert);
    const glm::vec4 light(glm::normalize(glm::vec3(0.4f, 0.8f, 0.45f)), 0.35f);
    auto material = [&](const std::string& name, glm::vec4 color, pipeline_handle pipeline = {}) -> result<material_handle> {
        const glm::vec4 constants[2] = {color, light};
        parameter_block_desc pd{.name = "crowd." + name};
        pd.set_constants(constants);
        if (animated_ && !pipeline.valid()) pd.textures = {{palette_, {.filter = texture_filter::nearest, .repeat = false}}};
        auto params = backend_.create_parameter_block(pd);
        if (!params) return params.err();
        parameters_.push_back(*params);
        return db_.add_material({.name = "crowd." + name, .passes = {{pipeline.valid() ? pipeline : *lambert, *params}}});
    };

    // The agent: its levels generated from the figure, each uploaded as a mesh; its materials
    // Lambert of their colours, or metallic-roughness as the file means them.
    std::vector<material_handle> own;
    const vertex_format pbr_format =
        animated_ ? format
                  : format.with_only({vertex_semantic::position, vertex_semantic::normal, vertex_semantic::uv, vertex_semantic::tangent});
    if (pbr && animated_ && !posed.morph_targets.empty()) {  // the morph targets skinned_pbr adds before skinning
        auto deltas = bake_morph_deltas(posed, agent.skeleton.joint_count());
        if (!deltas) return make_error(deltas.err().code, "crowd: " + deltas.err().message);
        auto texture = backend_.create_texture(deltas->texture("crowd.morph_deltas"));
        if (!texture) return texture.err();
        morphs_ = *texture;
    }
    material_handle pbr_suit{};
    if (pbr) {  // the figure's own materials, then the suit, a rough dielectric of its colour
        std::vector<material_data> looks = posed.materials;
        material_data cloth{.name = "suit", .diffuse = suit_color};
        cloth.roughness = 0.8f;
        looks.push_back(cloth);
        auto made = pbr_materials::create(backend_, db_, looks,
                                          {.name = "crowd", .format = pbr_format, .palette = animated_ ? palette_ : texture_handle{}, .morphs = morphs_});
        if (!made) return made.err();
        own.assign((*made)->materials().begin(), (*made)->materials().end() - 1);
        pbr_suit = (*made)->materials().back();
        pbr_.push_back(std::move(*made));
    } else {
        for (const material_data& md : figure.materials) {
            auto m = material(md.name, md.diffuse);
            if (!m) return m.err();
            own.push_back(*m);
        }
    }
    if (options_.lod_pixels.size() != options_.lod_ratios.size() + 1)
        return make_error(log_code::invalid_argument, "crowd: " + std::to_string(options_.lod_pixels.size()) +
                                                          " LOD thresholds for " + std::to_string(options_.lod_ratios.size() + 2) +
                                                          " levels (one per level after the first)");
    auto levels = generate_lods(posed, {.ratios = options_.lod_ratios});
    if (!levels) return levels.err();
    crowd_model model;
    auto suit = pbr ? result<material_handle>(pbr_suit) : material("suit", suit_color);
    if (!suit) return suit.err();
    model.variants = {material_handle{}, *suit};  // the figure's own materials, or one suit
    // The suited variant leaves the attachments (a hat, a bag: meshes attached to a joint) out.
    model.hidden = {{}, {}};
    for (std::size_t m = 0; m < figure.materials.size(); ++m)
        if (figure.materials[m].attachment) model.hidden[1].push_back(own[m]);
    for (std::size_t l = 0; l < levels->size(); ++l) {
        std::vector<material_handle> per_submesh;
        for (const submesh_data& sm : (*levels)[l].mesh.submeshes) per_submesh.push_back(own[sm.material]);
        auto mesh = db_.add_mesh((*levels)[l].mesh, per_submesh);
        if (!mesh) return mesh.err();
        model.levels.push_back({.mesh = *mesh, .min_pixels = options_.lod_pixels[l]});
    }
    // The impostor: the figure baked into views around it, once per variant (the suit's in its
    // colour), drawn as a quad with each atlas's material.
    lod_level impostor{.min_pixels = 0.0f, .depth_sorted = false};
    for (std::size_t v = 0; v < model.variants.size(); ++v) {
        mesh_data dressed = pbr ? posed : figure;
        dressed.pose_points.clear();
        if (v == 1) {
            // Without its attachments, as the suited variant draws it.
            std::vector<submesh_data> worn;
            for (const submesh_data& sm : dressed.submeshes)
                if (!dressed.materials[sm.material].attachment) worn.push_back(sm);
            if (!worn.empty()) dressed.submeshes = worn;
        }
        if (v == 1)
            for (material_data& md : dressed.materials) {
                md = {.name = md.name, .diffuse = suit_color};
                md.roughness = 0.8f;
            }
        dressed.joints.clear(), dressed.weights.clear();  // baked from the bind pose
        auto baked = impostor_atlas::bake(backend_, dressed,
                                          {.views = options_.impostor_views, .elevations = options_.impostor_elevations, .metallic_roughness = pbr});
        if (!baked) return baked.err();
        impostors_.push_back(std::make_unique<impostor_atlas>(std::move(*baked)));
        auto pipeline = backend_.create_pipeline(impostors_.back()->pipeline());
        if (!pipeline) return pipeline.err();
        pipelines_.push_back(*pipeline);
        auto params = backend_.create_parameter_block(pbr ? impostors_.back()->parameters(pbr_lighting{.towards_sun = glm::vec3(light)})
                                                          : impostors_.back()->parameters(glm::vec3(light), light.w));
        if (!params) return params.err();
        parameters_.push_back(*params);
        auto mat = db_.add_material({.name = "crowd.impostor" + std::to_string(v), .passes = {{*pipeline, *params}}});
        if (!mat) return mat.err();
        impostor.materials.push_back(*mat);
    }
    auto quad = db_.add_mesh(impostors_.front()->quad(), std::span(impostor.materials.data(), 1));
    if (!quad) return quad.err();
    impostor.mesh = *quad;
    model.levels.push_back(impostor);
    auto set = instance_set::create(db_, model);
    if (!set) return set.err();
    agents_ = std::make_unique<instance_set>(std::move(*set));
    agents_->lod = options_.lod;

    // The ground: one large quad, drawn from the renderer's own list.
    half_ = 0.5f * std::sqrt(float(options_.agents) / density);
    mesh_data ground{.name = "crowd.ground"};
    ground.positions = {{-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}};
    ground.normals.assign(4, {0, 1, 0});
    ground.indices = {0, 3, 2, 0, 2, 1};  // counter-clockwise seen from above
    ground.submeshes = {{0, 6, 0}};
    // A lit mesh of one material with its own pipeline: the figure's vertices may carry more
    // than the ground's and the buildings'.
    auto static_mesh = [&](const mesh_data& m, const std::string& name, glm::vec4 color) -> result<mesh_handle> {
        auto pipeline = backend_.create_pipeline(
            {.name = "crowd." + name, .program = "lambert", .format = interleaved_format(m), .cull = cull_mode::back});
        if (!pipeline) return pipeline.err();
        pipelines_.push_back(*pipeline);
        auto mat = material(name, color, *pipeline);
        if (!mat) return mat.err();
        return db_.add_mesh(m, std::span(&*mat, 1));
    };
    auto ground_mesh = static_mesh(ground, "ground", {0.42f, 0.48f, 0.36f, 1.0f});
    if (!ground_mesh) return ground_mesh.err();
    const float margin = 1.15f;  // past the border the agents turn at
    renderer_.submit(instance(*ground_mesh, glm::scale(glm::mat4(1.0f), glm::vec3(half_ * margin, 1.0f, half_ * margin))));

    // The buildings: boxes on a grid of blocks, as tall as 2.5 times the camera's height, so the
    // front rows hide much of the crowd behind them.
    if (options_.buildings > 0) {
        mesh_data box = make_shaded_box();
        box.name = "crowd.building";
        box.uvs.clear();
        box.submeshes = {{0, std::uint32_t(box.indices.size()), 0}};
        box.materials.resize(1);
        auto building_mesh = static_mesh(box, "building", {0.62f, 0.58f, 0.55f, 1.0f});
        if (!building_mesh) return building_mesh.err();
        const std::uint32_t n = options_.buildings;
        const float cell = 2.0f * half_ / float(n), height = 2.5f * eye_height(), side = 0.45f * cell;
        for (std::uint32_t i = 0; i < n; ++i)
            for (std::uint32_t j = 0; j < n; ++j) {
                const glm::vec3 centre(-half_ + (float(i) + 0.5f) * cell, 0.5f * height, -half_ + (float(j) + 0.5f) * cell);
                renderer_.submit(instance(*building_mesh, glm::translate(glm::mat4(1.0f), centre) *
                                                              glm::scale(glm::mat4(1.0f), glm::vec3(side, height, side))));
            }
    }

    // The agents, each from its own hash: position, heading, speed, size, tint, variant, and its
    // walk schedule (8 to 20 seconds walking, 2 to 5 standing) and phase.
    const std::uint32_t first = std::min(options_.first_agent, options_.agents);
    const std::uint32_t drawn = options_.drawn_agents ? std::min(options_.drawn_agents, options_.agents - first)
                                                      : options_.agents - first;
    agents_->reserve(drawn);
    walkers_ = std::make_unique<walkers>();
    walkers_->resize(drawn);
    for (std::uint32_t i = 0; i < drawn; ++i) {
        const std::uint64_t h = mix(first + i);  // agent first + i of the whole crowd
        const float x = (2.0f * unit(mix(h ^ 1)) - 1.0f) * half_, z = (2.0f * unit(mix(h ^ 2)) - 1.0f) * half_;
        const float angle = 2.0f * std::numbers::pi_v<float> * unit(mix(h ^ 3));
        const float speed = 0.8f + 0.8f * unit(mix(h ^ 4));  // units per second
        const float dx = std::sin(angle), dz = std::cos(angle);
        walkers& w = *walkers_;
        w.vx[i] = dx * speed * step_seconds;
        w.vz[i] = dz * speed * step_seconds;
        const auto walk = std::uint32_t((8.0f + 12.0f * unit(mix(h ^ 8))) / step_seconds);
        const auto stand = std::uint32_t((2.0f + 3.0f * unit(mix(h ^ 9))) / step_seconds);
        w.walk[i] = walk;
        w.period[i] = walk + stand;
        w.cycle[i] = std::uint32_t(mix(h ^ 10) % w.period[i]);
        // The walk at the agent's speed over the stride, from its phase; the idle at the same
        // clock. Both stay the agent's (a turn reflects its velocity, not its length): only the
        // clips change after (set_clips).
        instance_animation animation{.start = unit(mix(h ^ 11)),
                                     .speed = std::sqrt(w.vx[i] * w.vx[i] + w.vz[i] * w.vz[i]) / step_seconds / walk_stride};
        set_clips(animation, i, w.cycle[i]);
        agents_->add({.position = {x, 0.0f, z},
                      .rotation = heading(dx, dz),
                      .scale = 0.9f + 0.2f * unit(mix(h ^ 5)),
                      .tint = palette[mix(h ^ 6) % 8],
                      .variant = std::uint8_t(mix(h ^ 7) % 4 == 0 ? 1 : 0),
                      .animation = animation});
    }
    renderer_.submit(*agents_);
    if (options_.show_skeleton && animated_)
        if (status st = build_skeleton_view(agent); !st) return st;

    auto world = std::make_unique<default_pass>("world");
    world->clear_color = {0.55f, 0.65f, 0.80f, 1.0f};
    world_ = world.get();
    renderer_.add_pass(std::move(world));
    set_frame(0);
    return {};
}

void crowd::set_clips(instance_animation& a, std::uint32_t i, std::uint32_t cycle) const {
    // Within fade_steps of a change, the clip it left fades out.
    const walkers& w = *walkers_;
    const bool walking = cycle < w.walk[i];
    const std::uint32_t since = walking ? cycle : cycle - w.walk[i];
    a.clip = walking ? walk_ : idle_;
    a.blend_clip = walking ? idle_ : walk_;
    a.blend = since < fade_steps ? 1.0f - float(since) / float(fade_steps) : 0.0f;
}

void crowd::update() {
    // Each walking agent takes one step; one past the border turns back (its velocity's component
    // reflected, its rotation recomputed); an animated one changes clips when it stops or sets
    // off, and fades between them. Agents are independent: any split gives the same state. A set
    // in device memory is written whole from the last frame's state (no copy of its arrays);
    // one in its own memory is written in place, only what changes.
    const std::size_t n = agents_->size();
    const bool animated = animated_;
    const rewrite<glm::vec3> p = agents_->rewrite_positions();
    const rewrite<glm::quat> q = agents_->rewrite_rotations();
    const rewrite<instance_animation> anim = animated ? agents_->rewrite_animations() : rewrite<instance_animation>{};
    const bool whole = p.last.data() != p.next.data();
    const float half = half_;
    ++steps_;
    constexpr std::size_t chunk = std::size_t(1) << 14;
    renderer_.run_on_workers([&] {
        parallel_for(std::size_t(0), (n + chunk - 1) / chunk, [&](std::size_t c) {
            const std::size_t first = c * chunk, last = std::min(n, (c + 1) * chunk);
            step_walkers(*walkers_, first, last, p.last.data(), p.next.data(), half, animated ? fade_steps : 0);
            // The rarer work, agent by agent where the step flagged it: a turn at the border (the
            // rotation), a change of clip or a fade under way; and, for a set written whole, the
            // state that did not change carried over.
            const std::uint8_t* events = walkers_->events.data();
            if (whole) {
                std::copy(q.last.begin() + first, q.last.begin() + last, q.next.begin() + first);
                if (animated) std::copy(anim.last.begin() + first, anim.last.begin() + last, anim.next.begin() + first);
            }
            for_each_nonzero(events, first, last, [&](std::size_t i) {
                if (events[i] & walker_events::turned) {
                    const float vx = walkers_->vx[i], vz = walkers_->vz[i];
                    const float inv = 1.0f / std::sqrt(vx * vx + vz * vz);
                    q.next[i] = heading(vx * inv, vz * inv);
                }
                // Only the clips change (the phase and clip speed are the agent's own), so the
                // record is changed where it is, without reading the agent's other arrays.
                if (events[i] & walker_events::fading) set_clips(anim.next[i], std::uint32_t(i), walkers_->cycle[i]);
            });
        });
    });
}

void crowd::set_frame(std::uint64_t frame) {
    // Culled on the GPU, the agents live where the device reads them, so moving them copies nothing.
    if (renderer_.culling() == culling_mode::gpu && !agents_->placed())
        if (status st = renderer_.place_on_device(*agents_); !st)
            log(log_level::warning, st.err().code, "crowd: the agents stay in host memory: " + st.err().message);
    if (frame != frame_ && !frozen) {
        const auto start = profiler::clock::now();
        for (std::uint64_t f = frame_; f < frame; ++f) update();
        const auto end = profiler::clock::now();
        renderer_.profiler().record(stage::update, start, end);
        renderer_.profiler().add(stage::frame, std::chrono::duration<double, std::milli>(end - start).count());
    }
    frame_ = frame;
    renderer_.set_time(double(steps_) * step_seconds);
    if (skeletons_) {  // the skeleton view follows the agents
        const instance_set& agents = *agents_;  // read only: nothing of theirs is touched
        std::ranges::copy(agents.positions(), skeletons_->positions().begin());
        std::ranges::copy(agents.rotations(), skeletons_->rotations().begin());
        std::ranges::copy(agents.scales(), skeletons_->scales().begin());
        std::ranges::copy(agents.animations(), skeletons_->animations().begin());
    }
    // From above the plane's edge, looking in over the crowd; orbiting, around its centre.
    const float yaw = options_.orbit ? glm::radians(0.5f * float(frame)) : 0.0f;
    const glm::vec3 eye(std::sin(yaw) * half_ * 1.05f, eye_height(), std::cos(yaw) * half_ * 1.05f);
    const glm::vec3 target(std::sin(yaw) * half_ * 0.5f, 0.0f, std::cos(yaw) * half_ * 0.5f);
    camera& cam = world_->camera;
    cam.look_at(eye, target, {0.0f, 1.0f, 0.0f});
    cam.set_perspective(glm::radians(60.0f), float(options_.width) / float(options_.height), 0.1f, 2.5f * half_);
}

status crowd::build_skeleton_view(const animated_model& agent) {
    // One line from each joint's parent joint to it, each end skinned to its own joint only, so
    // it lands where the pose puts that joint; drawn over the agents (no depth test), yellow.
    const skeleton& s = agent.skeleton;
    const std::vector<std::int32_t> joint_of = s.joint_of_nodes();
    mesh_data lines{.name = "crowd.skeleton"};
    for (std::uint32_t j = 0; j < s.joint_count(); ++j) {
        std::int32_t parent = s.nodes[s.joint_nodes[j]].parent;
        while (parent >= 0 && joint_of[std::size_t(parent)] < 0) parent = s.nodes[std::size_t(parent)].parent;
        if (parent < 0) continue;
        for (std::uint32_t end : {std::uint32_t(joint_of[std::size_t(parent)]), j}) {
            lines.indices.push_back(std::uint32_t(lines.positions.size()));
            lines.positions.push_back(glm::vec3(glm::inverse(s.inverse_bind[end]) * glm::vec4(0, 0, 0, 1)));
            lines.joints.push_back({std::uint16_t(end), 0, 0, 0});
            lines.weights.push_back({1, 0, 0, 0});
        }
    }
    if (lines.indices.empty()) return make_error(log_code::invalid_argument, "crowd: the skeleton has no bones to show");
    lines.submeshes = {{0, std::uint32_t(lines.indices.size()), 0}};
    // Its bounds are the agent's, so a skeleton is culled where its agent is.
    const bounding_sphere& b = agents_->bounds();
    lines.pose_points = {b.center - glm::vec3(b.radius), b.center + glm::vec3(b.radius)};
    auto pipeline = backend_.create_pipeline({.name = "crowd.skeleton", .program = "skinned_flat_color",
                                              .format = interleaved_format(lines), .instance_inputs = instance_input::all,
                                              .primitive = primitive_type::lines, .cull = cull_mode::none,
                                              .depth_test = false, .depth_write = false});
    if (!pipeline) return pipeline.err();
    pipelines_.push_back(*pipeline);
    parameter_block_desc pd{.name = "crowd.skeleton"};
    pd.set_constants(glm::vec4(1.0f, 0.9f, 0.1f, 1.0f));
    pd.textures = {{palette_, {.filter = texture_filter::nearest, .repeat = false}}};
    auto params = backend_.create_parameter_block(pd);
    if (!params) return params.err();
    parameters_.push_back(*params);
    // Drawn after the opaque agents: a translucent material sorts last.
    auto mat = db_.add_material({.name = "crowd.skeleton", .passes = {{*pipeline, *params}}, .translucent = true});
    if (!mat) return mat.err();
    auto mesh = db_.add_mesh(lines, std::span(&*mat, 1));
    if (!mesh) return mesh.err();
    auto set = instance_set::create(db_, {.levels = {{.mesh = *mesh}}});
    if (!set) return set.err();
    skeletons_ = std::make_unique<instance_set>(std::move(*set));
    skeletons_->lod = false;
    for (std::uint32_t i = 0; i < agents_->size(); ++i)
        skeletons_->add({.position = agents_->positions()[i], .rotation = agents_->rotations()[i], .scale = agents_->scales()[i],
                         .animation = agents_->animations()[i]});
    renderer_.submit(*skeletons_);
    return {};
}

}  // namespace pace::pacemark
