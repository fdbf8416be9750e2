#include "pace/scenes/pacemark_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "pace/passes/clear_pass.hpp"
#include "pace/passes/debug_bounds_pass.hpp"
#include "pace/assets/gltf_export.hpp"
#include "pace/assets/gltf_import.hpp"
#include "pace/frame/instance.hpp"
#include "pace/assets/mesh_normals.hpp"
#include "pace/assets/obj_import.hpp"
#include "pace/scenes/figure.hpp"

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
    showcase_.reset();  // its passes are in the renderer, its materials in the database
    walkers_.reset();
    renderer_.reset();
    db_.reset();
    for (parameter_block_handle p : parameters_) (void)backend_.destroy(p);
    if (pipeline_.valid()) (void)backend_.destroy(pipeline_);
}

namespace {

// A glTF (.gltf, .glb, by the extension), or an OBJ.
result<animated_model> load_model(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".gltf" || ext == ".glb") return import_gltf(path);
    auto obj = import_obj(path);
    if (!obj) return obj.err();
    return animated_model{.mesh = std::move(*obj)};
}

}  // namespace

status scene::build(const scene_config& config) {
    config_ = config;
    if (config.instances == 0) return make_error(log_code::invalid_argument, "pacemark: 0 instances");
    const device_share& share = config.share;
    if (share.count == 0 || share.index >= share.count)
        return make_error(log_code::invalid_argument, "pacemark: device " + std::to_string(share.index) + " of " +
                                                          std::to_string(share.count));
    if (share.count > 1 && config.showcase)
        return make_error(log_code::invalid_argument, "pacemark: a share of the frame is drawn of the Pacemark grid or the "
                                                      "crowd scene (not the showcase)");
    mesh_data data;
    glm::mat4 fit{1.0f};  // places the mesh in a unit cell
    if (config.crowd_scene) return build_crowd(config);
    if (config.mesh_path.empty()) {
        data = config.showcase ? make_shaded_box() : make_box();
    } else {
        auto imported = load_model(config.mesh_path);
        if (!imported) return imported.err();
        data = std::move(imported->mesh);  // drawn as it stands
        glm::vec3 lo(INFINITY), hi(-INFINITY);
        for (const glm::vec3& p : data.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
        const float extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, 1e-6f});
        fit = glm::scale(glm::mat4(1.0f), glm::vec3(1.0f / extent)) * glm::translate(glm::mat4(1.0f), -(lo + hi) * 0.5f);
    }
    triangles_per_instance_ = static_cast<std::uint32_t>(data.indices.size() / 3);
    db_ = std::make_unique<scene_database>(backend_);
    renderer_ = std::make_unique<pace::renderer>(backend_, *db_, config.width, config.height);
    if (config.showcase) {
        auto sc = pacemark::showcase::create(backend_, *db_, *renderer_,
                                             {.instances = config.instances, .width = config.width, .height = config.height},
                                             std::move(data), fit, config.passes ? *config.passes : showcase_config());
        if (!sc) return sc.err();
        showcase_ = std::move(*sc);
        side_ = showcase_->side();
        set_frame(0);
        return {};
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

    side_ = grid_side(config.instances);
    auto world = std::make_unique<default_pass>("world");
    world->clear_color = {0.1f, 0.1f, 0.1f, 1.0f};
    world->clear_depth = 1.0f;
    if (share.split == frame_split::sort_first && share.count > 1)
        world->scissor = glm::ivec4(share.tile.x, share.tile.y, share.tile.width, share.tile.height);
    world_ = world.get();
    renderer_->add_pass(std::move(world));
    if (config.crowd == submission::every_frame) crowd_.reserve(config.instances);
    const bool slab = share.split == frame_split::sort_last;
    const auto first = std::uint32_t(slab ? std::uint64_t(config.instances) * share.index / share.count : 0);
    const auto last = std::uint32_t(slab ? std::uint64_t(config.instances) * (share.index + 1) / share.count : config.instances);
    for (std::uint32_t i = first; i < last; ++i) {
        const instance one(*mesh, glm::translate(glm::mat4(1.0f), cell_center(i, side_)) * fit);
        switch (config.crowd) {
            case submission::once: renderer_->submit(one); break;
            case submission::every_frame: crowd_.push_back(one); break;
            case submission::precompiled: crowd_list_.submit(*db_, one); break;
        }
    }
    if (config.crowd == submission::precompiled) {
        crowd_list_.precompile();
        renderer_->submit(crowd_list_);
    }
    set_frame(0);
    return {};
}

status scene::build_crowd(const scene_config& config) {
    // The agent: the built-in walker (written to a GLB and read back, the way a file comes in),
    // or the given mesh, fitted to the figure's place: 1.8 units tall, feet at y = 0, centred.
    animated_model agent;
    if (config.mesh_path.empty()) {
        auto bytes = export_gltf(make_walker(), true);
        if (!bytes) return bytes.err();
        auto walker = import_gltf_bytes(*bytes, "walker.glb");
        if (!walker) return walker.err();
        agent = std::move(*walker);
    } else {
        auto loaded = load_model(config.mesh_path);
        if (!loaded) return loaded.err();
        agent = std::move(*loaded);
        fit_height(agent, 1.8f);
        if (agent.mesh.normals.size() != agent.mesh.positions.size()) fill_normals(agent.mesh);
    }
    const mesh_data& figure = agent.mesh;
    triangles_per_instance_ = static_cast<std::uint32_t>(figure.indices.size() / 3);
    db_ = std::make_unique<scene_database>(backend_);
    renderer_ = std::make_unique<pace::renderer>(backend_, *db_, config.width, config.height);
    crowd::options co{.agents = config.instances, .width = config.width, .height = config.height,
                      .orbit = config.orbit, .lod = config.lod, .impostor_views = config.impostor_views,
                      .impostor_elevations = config.impostor_elevations, .animation = config.animation,
                      .show_skeleton = config.show_skeleton, .bake_rate = config.bake_rate};
    co.buildings = config.buildings;
    co.metallic_roughness = config.metallic_roughness;
    if (!config.lod_pixels.empty()) co.lod_pixels = config.lod_pixels;
    // A share of the frame: sort-last a slab of the agents (by index: they walk, so no slab
    // stays a place), sort-first the whole crowd culled against and drawn into its columns.
    const device_share& share = config.share;
    if (share.count > 1 && share.split == frame_split::sort_last) {
        co.first_agent = std::uint32_t(std::uint64_t(config.instances) * share.index / share.count);
        co.drawn_agents = std::uint32_t(std::uint64_t(config.instances) * (share.index + 1) / share.count) - co.first_agent;
        if (co.drawn_agents == 0)
            return make_error(log_code::invalid_argument, "pacemark: device " + std::to_string(share.index) + " of " +
                                                              std::to_string(share.count) + " has none of the " +
                                                              std::to_string(config.instances) + " agents");
    }
    auto c = crowd::create(backend_, *db_, *renderer_, co, agent);
    if (!c) return c.err();
    walkers_ = std::move(*c);
    if (share.count > 1 && share.split == frame_split::sort_first)
        walkers_->world().scissor = glm::ivec4(share.tile.x, share.tile.y, share.tile.width, share.tile.height);
    side_ = static_cast<std::uint32_t>(2.0f * walkers_->ground_half());
    set_frame(0);
    return {};
}

void scene::set_frame(std::uint64_t frame) {
    if (showcase_) {
        showcase_->set_frame(frame);
        return;
    }
    if (walkers_) {
        walkers_->set_frame(frame);
        return;
    }
    if (config_.crowd == submission::every_frame) {
        // The thesis's loop: every frame the application submits its renderables again. The span
        // is the frame's too, so the frame's time includes it.
        const auto start = profiler::clock::now();
        renderer_->clear_submission_list();
        for (const instance& one : crowd_) renderer_->submit(one);
        const auto end = profiler::clock::now();
        renderer_->profiler().record(stage::resubmit, start, end);
        renderer_->profiler().add(stage::frame, std::chrono::duration<double, std::milli>(end - start).count());
    }
    camera& cam = world_->camera;
    cam.look_at(glm::vec3(0.0f), view_direction(frame), {0.0f, 1.0f, 0.0f});
    cam.set_perspective(glm::radians(60.0f), float(config_.width) / float(config_.height), 0.1f, 4.0f * float(side_));
}

status scene::resize(std::uint32_t width, std::uint32_t height) {
    if (status s = renderer_->resize(width, height); !s) return s;
    config_.width = width, config_.height = height;
    if (showcase_) showcase_->set_size(width, height);
    if (walkers_) walkers_->set_size(width, height);
    return {};
}

}  // namespace pace::pacemark
