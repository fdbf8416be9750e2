#include "pace/scenes/asset_view.hpp"

#include <cctype>
#include <cmath>

#include "pace/assets/animation_bake.hpp"
#include "pace/assets/gltf_import.hpp"
#include "pace/assets/mesh_normals.hpp"
#include "pace/assets/metallic_roughness.hpp"
#include "pace/assets/obj_import.hpp"
#include "pace/frame/instance.hpp"
#include "pace/frame/instance_set.hpp"
#include "pace/frame/renderer.hpp"
#include "pace/frame/scene_database.hpp"
#include "pace/passes/default_pass.hpp"

namespace pace {

struct asset_view::state {
    backend& b;
    scene_database db;
    renderer r;
    default_pass* world = nullptr;
    texture_handle palette{}, morphs{};
    std::unique_ptr<pbr_materials> materials;
    std::unique_ptr<instance_set> skinned;  // the posed model, or
    std::unique_ptr<instance> still;        // the static one
    std::uint16_t clip = 0;
    float seconds = 0.0f;
    std::string summary;

    state(backend& be, std::uint32_t w, std::uint32_t h) : b(be), db(be), r(be, db, w, h) {}
    ~state() {
        skinned.reset(), still.reset(), materials.reset();
        if (palette.valid()) (void)b.destroy(palette);
        if (morphs.valid()) (void)b.destroy(morphs);
    }
};

asset_view::asset_view(std::unique_ptr<state> s) : s_(std::move(s)) {}
asset_view::~asset_view() = default;

result<animated_model> read_asset(const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".obj") {
        auto mesh = import_obj(file);
        if (!mesh) return mesh.err();
        // The MTL's map_Kd, decoded (the importer kept its path inside the OBJ's folder).
        for (material_data& md : mesh->materials)
            if (!md.diffuse_image && !md.diffuse_texture.empty()) {
                auto image = read_png(md.diffuse_texture);
                if (!image) return make_error(image.err().code, file.string() + ": material '" + md.name + "': " + image.err().message);
                md.diffuse_image = std::make_shared<const image_rgba8>(std::move(*image));
            }
        return animated_model{.mesh = std::move(*mesh)};
    }
    if (ext == ".gltf" || ext == ".glb") return import_gltf(file);
    return make_error(log_code::invalid_argument, file.string() + ": not a model Pace reads (.gltf, .glb or .obj)");
}

result<std::unique_ptr<asset_view>> asset_view::create(backend& b, animated_model model, const std::string& name,
                                                       const asset_view_options& o) {
    if (o.width == 0 || o.height == 0 || o.width > 8192 || o.height > 8192)
        return make_error(log_code::invalid_argument, "asset view: a frame of " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                                                          " (1 to 8192 a side)");
    auto s = std::make_unique<state>(b, o.width, o.height);
    mesh_data& mesh = model.mesh;
    if (mesh.normals.size() != mesh.positions.size()) mesh.normals.clear(), fill_normals(mesh);
    prepare_for_pbr(mesh);
    const bool skinned = model.skeleton.joint_count() > 0 && mesh.joints.size() == mesh.positions.size();
    if (skinned && !o.clip.empty() && !model.find_clip(o.clip))
        return make_error(log_code::invalid_argument, name + ": no clip named '" + o.clip + "'");
    // The bounds every pose reaches, for the camera (and culling).
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const glm::vec3& p : mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    std::string played = "static";
    if (skinned) {
        auto palette = bake_palette(model.skeleton, model.clips);
        if (!palette) return make_error(palette.err().code, name + ": " + palette.err().message);
        auto texture = b.create_texture(palette->texture(name + ".palette"));
        if (!texture) return texture.err();
        s->palette = *texture;
        s->clip = std::uint16_t(o.clip.empty() ? 0 : *model.find_clip(o.clip));
        if (!model.clips.empty()) {
            const animation_clip& c = model.clips[s->clip];
            s->seconds = c.duration;
            played = "clip '" + c.name + "' (" + std::to_string(c.duration).substr(0, 5) + " s)";
            add_pose_points(mesh, *palette, s->clip);
        } else {
            played = "bind pose (no clips)";
        }
        for (const glm::vec3& p : mesh.pose_points) lo = glm::min(lo, p), hi = glm::max(hi, p);
    }
    vertex_format format = interleaved_format(mesh);
    if (!skinned)
        format = format.with_only({vertex_semantic::position, vertex_semantic::normal, vertex_semantic::uv, vertex_semantic::tangent});
    // The morph targets a skinned program adds before skinning.
    if (skinned) {
        auto deltas = bake_morph_deltas(mesh, model.skeleton.joint_count());
        if (!deltas) return make_error(deltas.err().code, name + ": " + deltas.err().message);
        auto texture = b.create_texture(deltas->texture(name + ".morph_deltas"));
        if (!texture) return texture.err();
        s->morphs = *texture;
    }
    auto materials = pbr_materials::create(b, s->db, mesh.materials, {.name = name, .format = format, .palette = s->palette, .morphs = s->morphs});
    if (!materials) return materials.err();
    s->materials = std::move(*materials);
    auto uploaded = s->db.add_mesh(mesh, s->materials->per_submesh(mesh));
    if (!uploaded) return uploaded.err();
    if (skinned) {
        auto set = instance_set::create(s->db, {.levels = {{.mesh = *uploaded}}});
        if (!set) return set.err();
        s->skinned = std::make_unique<instance_set>(std::move(*set));
        s->skinned->lod = false;
        s->skinned->add({.animation = {.clip = s->clip, .speed = 0.0f}});
        s->r.submit(*s->skinned);
    } else {
        s->still = std::make_unique<instance>(*uploaded, glm::mat4(1.0f));
        s->r.submit(*s->still);
    }
    // The camera: the bounds' sphere in a 40-degree view from the front three-quarters.
    auto world = std::make_unique<default_pass>("world");
    s->world = world.get();
    s->r.add_pass(std::move(world));
    const glm::vec3 centre = 0.5f * (lo + hi);
    const float radius = std::max(0.5f * glm::length(hi - lo), 1e-6f);
    const float fov = glm::radians(40.0f), aspect = float(o.width) / float(o.height);
    const float fit = radius / std::sin(0.5f * std::min(fov, 2.0f * std::atan(std::tan(0.5f * fov) * aspect)));
    const glm::vec3 eye = centre + glm::normalize(glm::vec3(0.45f, 0.3f, 1.0f)) * fit * 1.1f;
    s->world->clear_color = {0.18f, 0.19f, 0.21f, 1.0f};
    s->world->camera.look_at(eye, centre);
    s->world->camera.set_perspective(fov, aspect, std::max(fit * 1.1f - radius * 1.5f, fit * 1e-3f), fit * 1.1f + radius * 1.5f);
    const std::size_t targets = mesh.morph_targets.size();
    std::uint32_t textures = 0;
    for (const material_data& md : mesh.materials)
        textures += !!md.diffuse_image + !!md.metallic_roughness_image + !!md.normal_image + !!md.occlusion_image + !!md.emissive_image;
    s->summary = std::to_string(mesh.positions.size()) + " vertices, " + std::to_string(mesh.indices.size() / 3) + " triangles, " +
                 std::to_string(mesh.materials.size()) + " material" + (mesh.materials.size() == 1 ? "" : "s") + " (" +
                 std::to_string(textures) + " texture" + (textures == 1 ? "" : "s") + ")" +
                 (skinned ? ", " + std::to_string(model.skeleton.joint_count()) + " joints, " + played : ", static") +
                 (targets ? ", " + std::to_string(targets) + " morph target" + (targets == 1 ? "" : "s") : "");
    return std::unique_ptr<asset_view>(new asset_view(std::move(s)));
}

result<image_rgba8> asset_view::draw(float seconds) {
    if (s_->skinned) s_->skinned->animations()[0] = {.clip = s_->clip, .start = seconds, .speed = 0.0f};
    if (status st = s_->r.render(); !st) return st.err();
    if (status st = s_->b.finish(); !st) return st.err();
    return s_->b.read_pixels({});
}

float asset_view::clip_seconds() const { return s_->seconds; }
const std::string& asset_view::summary() const { return s_->summary; }

}  // namespace pace
