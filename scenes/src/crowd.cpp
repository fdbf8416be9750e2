#include "pace/scenes/crowd.hpp"

#include <cmath>
#include <numbers>

#include "pace/impostor_bake.hpp"
#include "pace/instance.hpp"
#include "pace/lod_generate.hpp"
#include "pace/parallel.hpp"

namespace pace::pacemark {

namespace {

// Agents per square unit of ground: a dense crowd with room to walk.
constexpr float density = 0.2f;
// The palette the agents' tints come from (RGBA, r lowest): light, so the materials show.
constexpr std::uint32_t palette[8] = {0xff6060f0u, 0xff60c0f0u, 0xff60f0a0u, 0xfff0d060u,
                                      0xfff07080u, 0xffc0c0c0u, 0xff50a0ffu, 0xffa060f0u};

constexpr glm::vec4 suit_color{0.30f, 0.33f, 0.45f, 1.0f};  // the second variant's one material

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
                                             const mesh_data& figure) {
    if (o.agents == 0) return make_error(log_code::invalid_argument, "crowd: 0 agents");
    std::unique_ptr<crowd> c(new crowd(b, db, r, o));
    if (status st = c->build(figure); !st) return st.err();
    return c;
}

crowd::~crowd() {
    for (parameter_block_handle p : parameters_) (void)backend_.destroy(p);
    for (pipeline_handle p : pipelines_) (void)backend_.destroy(p);
}

status crowd::build(const mesh_data& figure) {
    if (figure.normals.size() != figure.positions.size())
        return make_error(log_code::invalid_argument, "crowd: the agent mesh '" + figure.name + "' needs a normal per vertex");
    auto lambert = backend_.create_pipeline(
        {.name = "crowd.lambert", .program = "lambert",
         .format = interleaved_format(figure).with_only({vertex_semantic::position, vertex_semantic::normal}),
         .cull = cull_mode::back});
    if (!lambert) return lambert.err();
    pipelines_.push_back(*lambert);
    const glm::vec4 light(glm::normalize(glm::vec3(0.4f, 0.8f, 0.45f)), 0.35f);
    auto material = [&](const std::string& name, glm::vec4 color, pipeline_handle pipeline = {}) -> result<material_handle> {
        const glm::vec4 constants[2] = {color, light};
        parameter_block_desc pd{.name = "crowd." + name};
        pd.set_constants(constants);
        auto params = backend_.create_parameter_block(pd);
        if (!params) return params.err();
        parameters_.push_back(*params);
        return db_.add_material({.name = "crowd." + name, .passes = {{pipeline.valid() ? pipeline : *lambert, *params}}});
    };

    // The agent: its levels generated from the figure, each uploaded as a mesh.
    std::vector<material_handle> own;
    for (const material_data& md : figure.materials) {
        auto m = material(md.name, md.diffuse);
        if (!m) return m.err();
        own.push_back(*m);
    }
    if (options_.lod_pixels.size() != options_.lod_ratios.size() + 1)
        return make_error(log_code::invalid_argument, "crowd: " + std::to_string(options_.lod_pixels.size()) +
                                                          " LOD thresholds for " + std::to_string(options_.lod_ratios.size() + 2) +
                                                          " levels (one per level after the first)");
    auto levels = generate_lods(figure, {.ratios = options_.lod_ratios});
    if (!levels) return levels.err();
    crowd_model model;
    auto suit = material("suit", suit_color);
    if (!suit) return suit.err();
    model.variants = {material_handle{}, *suit};  // the figure's own materials, or one suit
    for (std::size_t l = 0; l < levels->size(); ++l) {
        std::vector<material_handle> per_submesh;
        for (const submesh_data& sm : (*levels)[l].mesh.submeshes) per_submesh.push_back(own[sm.material]);
        auto mesh = db_.add_mesh((*levels)[l].mesh, per_submesh);
        if (!mesh) return mesh.err();
        model.levels.push_back({.mesh = *mesh, .min_pixels = options_.lod_pixels[l]});
    }
    // The impostor: the figure baked into views around it, once per variant (the suit's in its
    // colour), drawn as a quad with each atlas's material.
    lod_level impostor{.min_pixels = 0.0f};
    for (std::size_t v = 0; v < model.variants.size(); ++v) {
        mesh_data dressed = figure;
        if (v == 1)
            for (material_data& md : dressed.materials) md.diffuse = suit_color;
        auto baked = impostor_atlas::bake(backend_, dressed,
                                          {.views = options_.impostor_views, .elevations = options_.impostor_elevations});
        if (!baked) return baked.err();
        impostors_.push_back(std::make_unique<impostor_atlas>(std::move(*baked)));
        auto pipeline = backend_.create_pipeline(impostors_.back()->pipeline());
        if (!pipeline) return pipeline.err();
        pipelines_.push_back(*pipeline);
        auto params = backend_.create_parameter_block(impostors_.back()->parameters(glm::vec3(light), light.w));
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
    // Its own pipeline: the figure's vertices may carry more than the ground's.
    auto ground_pipeline = backend_.create_pipeline(
        {.name = "crowd.ground", .program = "lambert", .format = interleaved_format(ground), .cull = cull_mode::back});
    if (!ground_pipeline) return ground_pipeline.err();
    pipelines_.push_back(*ground_pipeline);
    auto ground_material = material("ground", {0.42f, 0.48f, 0.36f, 1.0f}, *ground_pipeline);
    if (!ground_material) return ground_material.err();
    auto ground_mesh = db_.add_mesh(ground, std::span(&*ground_material, 1));
    if (!ground_mesh) return ground_mesh.err();
    const float margin = 1.15f;  // past the border the agents turn at
    renderer_.submit(instance(*ground_mesh, glm::scale(glm::mat4(1.0f), glm::vec3(half_ * margin, 1.0f, half_ * margin))));

    // The agents, each from its own hash: position, heading, speed, size, tint and variant.
    agents_->reserve(options_.agents);
    vx_.resize(options_.agents);
    vz_.resize(options_.agents);
    for (std::uint32_t i = 0; i < options_.agents; ++i) {
        const std::uint64_t h = mix(i);
        const float x = (2.0f * unit(mix(h ^ 1)) - 1.0f) * half_, z = (2.0f * unit(mix(h ^ 2)) - 1.0f) * half_;
        const float angle = 2.0f * std::numbers::pi_v<float> * unit(mix(h ^ 3));
        const float speed = 0.8f + 0.8f * unit(mix(h ^ 4));  // units per second
        const float dx = std::sin(angle), dz = std::cos(angle);
        vx_[i] = dx * speed * step_seconds;
        vz_[i] = dz * speed * step_seconds;
        agents_->add({.position = {x, 0.0f, z},
                      .rotation = heading(dx, dz),
                      .scale = 0.9f + 0.2f * unit(mix(h ^ 5)),
                      .tint = palette[mix(h ^ 6) % 8],
                      .variant = std::uint8_t(mix(h ^ 7) % 4 == 0 ? 1 : 0)});
    }
    renderer_.submit(*agents_);

    auto world = std::make_unique<default_pass>("world");
    world->clear_color = {0.55f, 0.65f, 0.80f, 1.0f};
    world_ = world.get();
    renderer_.add_pass(std::move(world));
    set_frame(0);
    return {};
}

void crowd::update() {
    // Each agent walks one step; one past the border turns back (its velocity's component
    // reflected, its rotation recomputed). Agents are independent: any split gives the same state.
    const std::size_t n = agents_->size();
    glm::vec3* p = agents_->positions().data();
    glm::quat* q = agents_->rotations().data();
    float* vx = vx_.data();
    float* vz = vz_.data();
    const float half = half_;
    constexpr std::size_t chunk = std::size_t(1) << 14;
    renderer_.run_on_workers([&] {
        parallel_for(std::size_t(0), (n + chunk - 1) / chunk, [&](std::size_t c) {
            for (std::size_t i = c * chunk, e = std::min(n, (c + 1) * chunk); i < e; ++i) {
                p[i].x += vx[i];
                p[i].z += vz[i];
                const bool turn_x = (p[i].x > half && vx[i] > 0) || (p[i].x < -half && vx[i] < 0);
                const bool turn_z = (p[i].z > half && vz[i] > 0) || (p[i].z < -half && vz[i] < 0);
                if (turn_x | turn_z) [[unlikely]] {
                    if (turn_x) vx[i] = -vx[i];
                    if (turn_z) vz[i] = -vz[i];
                    const float inv = 1.0f / std::sqrt(vx[i] * vx[i] + vz[i] * vz[i]);
                    q[i] = heading(vx[i] * inv, vz[i] * inv);
                }
            }
        });
    });
}

void crowd::set_frame(std::uint64_t frame) {
    if (frame != frame_ && !frozen) {
        const auto start = profiler::clock::now();
        for (std::uint64_t f = frame_; f < frame; ++f) update();
        const auto end = profiler::clock::now();
        renderer_.profiler().record(stage::update, start, end);
        renderer_.profiler().add(stage::frame, std::chrono::duration<double, std::milli>(end - start).count());
    }
    frame_ = frame;
    // From above the plane's edge, looking in over the crowd; orbiting, around its centre.
    const float yaw = options_.orbit ? glm::radians(0.5f * float(frame)) : 0.0f;
    const glm::vec3 eye(std::sin(yaw) * half_ * 1.05f, 6.0f + 0.01f * half_, std::cos(yaw) * half_ * 1.05f);
    const glm::vec3 target(std::sin(yaw) * half_ * 0.5f, 0.0f, std::cos(yaw) * half_ * 0.5f);
    camera& cam = world_->camera;
    cam.look_at(eye, target, {0.0f, 1.0f, 0.0f});
    cam.set_perspective(glm::radians(60.0f), float(options_.width) / float(options_.height), 0.1f, 2.5f * half_);
}

}  // namespace pace::pacemark
