#include "pace/assets/impostor_bake.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <tuple>

#include "pace/passes/default_pass.hpp"
#include "pace/frame/instance.hpp"
#include "pace/assets/mesh_normals.hpp"
#include "pace/assets/metallic_roughness.hpp"
#include "pace/base/image.hpp"
#include "pace/frame/renderer.hpp"
#include "pace/frame/scene_database.hpp"

namespace pace {

namespace {

constexpr std::uint32_t max_views = 64, max_tile = 1024, max_atlas_width = 8192;

// The bake's own resources: its pipelines and parameter blocks, destroyed after the frames
// that use them are done.
struct bake_resources {
    backend& b;
    std::vector<pipeline_handle> pipelines;
    std::vector<parameter_block_handle> blocks;
    std::vector<texture_handle> textures;
    ~bake_resources() {
        (void)b.finish();
        for (parameter_block_handle p : blocks) (void)b.destroy(p);
        for (texture_handle t : textures) (void)b.destroy(t);
        for (pipeline_handle p : pipelines) (void)b.destroy(p);
    }
};

}  // namespace

result<impostor_atlas> impostor_atlas::bake(backend& b, const mesh_data& in, const impostor_options& o) {
    if (in.positions.empty() || in.indices.empty() || in.submeshes.empty())
        return make_error(log_code::invalid_argument, "impostor: mesh '" + in.name + "' has no geometry");
    if (o.views == 0 || o.views > max_views)
        return make_error(log_code::out_of_range, "impostor: " + std::to_string(o.views) + " views (1 to 64)");
    if (o.elevations == 0 || o.elevations > 8 || !(o.elevation_step >= 0.0f) ||
        float(o.elevations - 1) * o.elevation_step > 1.5708f)
        return make_error(log_code::out_of_range, "impostor: " + std::to_string(o.elevations) + " elevations " +
                                                      std::to_string(o.elevation_step) + " rad apart (1 to 8, at most 90 degrees up)");
    if (o.tile_width == 0 || o.tile_height == 0 || o.tile_width > max_tile || o.tile_height > max_tile ||
        o.views * o.tile_width > max_atlas_width || o.elevations * o.tile_height > max_atlas_width)
        return make_error(log_code::out_of_range, "impostor: tiles of " + std::to_string(o.tile_width) + "x" +
                                                      std::to_string(o.tile_height) + " (1 to 1024 each, " +
                                                      std::to_string(max_atlas_width) + " wide in all)");
    for (const submesh_data& sm : in.submeshes)
        if (sm.material >= in.materials.size())
            return make_error(log_code::invalid_argument, "impostor: mesh '" + in.name + "' has a submesh without a material");
    mesh_data m = in;
    fill_normals(m);
    const bool pbr = o.metallic_roughness;
    if (pbr) prepare_for_pbr(m);  // coordinates and tangents, for its textures

    // The silhouette from any of the directions: across, the widest distance from the axis;
    // up, the extent along each view's up vector about the middle of the mesh's height. A
    // little padding keeps the filter from reaching a neighbouring tile.
    float half_width = 0.0f, bottom = INFINITY, top = -INFINITY;
    for (const glm::vec3& p : m.positions) {
        half_width = std::max(half_width, std::sqrt(p.x * p.x + p.z * p.z));
        bottom = std::min(bottom, p.y);
        top = std::max(top, p.y);
    }
    const float centre = 0.5f * (bottom + top);
    auto view_direction = [&](std::uint32_t k, std::uint32_t row) {
        const float a = 2.0f * std::numbers::pi_v<float> * float(k) / float(o.views), e = float(row) * o.elevation_step;
        return glm::vec3(std::sin(a) * std::cos(e), std::sin(e), std::cos(a) * std::cos(e));
    };
    float lo = INFINITY, hi = -INFINITY;
    for (std::uint32_t row = 0; row < o.elevations; ++row)
        for (std::uint32_t k = 0; k < o.views; ++k) {
            const glm::vec3 d = view_direction(k, row);
            const glm::vec3 up = glm::normalize(glm::vec3(0, 1, 0) - d * d.y);  // the camera's up
            for (const glm::vec3& p : m.positions) {
                const float y = glm::dot(p - glm::vec3(0, centre, 0), up);
                lo = std::min(lo, y);
                hi = std::max(hi, y);
            }
        }
    const float pad_x = half_width * (1.0f / float(o.tile_width)) * 2.0f + 1e-4f;
    const float pad_y = (hi - lo) * (1.0f / float(o.tile_height)) * 2.0f + 1e-4f;
    half_width += pad_x;
    lo -= pad_y;
    hi += pad_y;

    impostor_atlas out(b);
    out.views_ = o.views;
    out.elevations_ = o.elevations;
    out.step_ = o.elevation_step;
    out.centre_ = centre;
    out.quad_.name = in.name + ".impostor";
    out.quad_.positions = {{-half_width, lo, 0}, {half_width, lo, 0}, {half_width, hi, 0}, {-half_width, hi, 0}};
    out.quad_.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    out.quad_.indices = {0, 1, 2, 0, 2, 3};
    out.quad_.submeshes = {{0, 6, 0}};
    out.quad_.materials = {{"impostor", glm::vec4(1.0f), {}}};

    const std::uint32_t width = o.views * o.tile_width, height = o.elevations * o.tile_height;
    std::vector<std::tuple<render_target_handle*, texture_handle*, const char*>> atlases = {
        {&out.albedo_target_, &out.albedo_texture_, "albedo"}, {&out.normal_target_, &out.normal_texture_, "normals"}};
    if (pbr) atlases.emplace_back(&out.surface_target_, &out.surface_texture_, "surface");
    for (auto [target, texture, name] : atlases) {
        auto t = b.create_render_target({.name = in.name + ".impostor." + name, .width = width, .height = height});
        if (!t) return t.err();
        *target = *t;
        auto tex = b.target_texture(*t);
        if (!tex) return tex.err();
        *texture = *tex;
    }

    // The mesh twice: with its materials' colours (flat, unlit) and with its normals as colour.
    bake_resources res{b, {}, {}};
    scene_database db(b);
    const vertex_format format = interleaved_format(m);
    auto flat = b.create_pipeline(
        {.name = "impostor.bake.albedo", .program = "flat_color", .format = format.with_only({vertex_semantic::position})});
    if (!flat) return flat.err();
    res.pipelines.push_back(*flat);
    auto normal = b.create_pipeline({.name = "impostor.bake.normals", .program = "impostor_normal",
                                     .format = format.with_only({vertex_semantic::position, vertex_semantic::normal}),
                                     .instance_inputs = instance_input::transform});
    if (!normal) return normal.err();
    res.pipelines.push_back(*normal);
    // A bake material: `pipeline` with its constants and textures, the block released after the bake.
    auto material = [&](const std::string& name, pipeline_handle pipeline, glm::vec4 constants,
                        std::vector<texture_binding> textures = {}) -> result<material_handle> {
        parameter_block_desc pd{.name = name, .textures = std::move(textures)};
        pd.set_constants(constants);
        auto p = b.create_parameter_block(pd);
        if (!p) return p.err();
        res.blocks.push_back(*p);
        return db.add_material({.name = name, .passes = {{pipeline, *p}}});
    };
    // A metallic-roughness bake samples the materials' textures: the base colour (sRGB, so the
    // albedo atlas holds linear values) and the metallic-roughness and occlusion ones.
    pipeline_handle textured{}, surface{}, mapped{};
    if (pbr) {
        auto mp = b.create_pipeline({.name = "impostor.bake.mapped_normals", .program = "impostor_pbr_normal",
                                     .format = format.with_only({vertex_semantic::position, vertex_semantic::normal, vertex_semantic::uv,
                                                                 vertex_semantic::tangent}),
                                     .instance_inputs = instance_input::transform});
        if (!mp) return mp.err();
        res.pipelines.push_back(mapped = *mp);
        auto t = b.create_pipeline({.name = "impostor.bake.base_color", .program = "textured",
                                    .format = format.with_only({vertex_semantic::position, vertex_semantic::uv})});
        if (!t) return t.err();
        res.pipelines.push_back(textured = *t);
        auto sp = b.create_pipeline({.name = "impostor.bake.surface", .program = "impostor_surface",
                                     .format = format.with_only({vertex_semantic::position, vertex_semantic::uv}),
                                     .instance_inputs = instance_input::transform});
        if (!sp) return sp.err();
        res.pipelines.push_back(surface = *sp);
    }
    // Each image once however many materials name it, and one 1x1 texture per empty slot's kind.
    std::map<std::tuple<const image_rgba8*, bool, bool>, texture_handle> uploaded;
    auto texture_of = [&](const std::shared_ptr<const image_rgba8>& image, bool srgb, const std::string& what,
                          bool flat_normal = false) -> result<texture_handle> {
        static constexpr std::uint8_t white[4] = {255, 255, 255, 255}, flat[4] = {128, 128, 255, 255};
        const auto key = std::make_tuple(image.get(), srgb, flat_normal);
        if (auto it = uploaded.find(key); it != uploaded.end()) return it->second;
        auto t = image ? b.create_texture({.name = "impostor.bake." + what, .width = image->width, .height = image->height,
                                           .format = srgb ? texture_format::srgb8_alpha8 : texture_format::rgba8,
                                           .generate_mipmaps = true, .pixels = std::as_bytes(std::span(image->pixels))})
                       : b.create_texture({.name = "impostor.bake." + what, .width = 1, .height = 1,
                                           .format = srgb ? texture_format::srgb8_alpha8 : texture_format::rgba8,
                                           .pixels = std::as_bytes(std::span(flat_normal ? flat : white))});
        if (!t) return t.err();
        res.textures.push_back(*t);
        uploaded.emplace(key, *t);
        return *t;
    };
    const sampler_desc trilinear{.filter = texture_filter::linear_mipmap, .repeat = true};
    std::vector<material_handle> colours, surfaces, normals;
    for (const material_data& md : m.materials) {
        if (!pbr) {
            auto mat = material("impostor.bake." + md.name, *flat, glm::vec4(glm::vec3(md.diffuse), 1.0f));
            if (!mat) return mat.err();
            colours.push_back(*mat);
            continue;
        }
        auto base = texture_of(md.diffuse_image, true, md.name + ".base_color");
        if (!base) return base.err();
        auto mr = texture_of(md.metallic_roughness_image, false, md.name + ".metallic_roughness");
        if (!mr) return mr.err();
        auto occlusion = texture_of(md.occlusion_image, false, md.name + ".occlusion");
        if (!occlusion) return occlusion.err();
        auto nt = texture_of(md.normal_image, false, md.name + ".normal", true);
        if (!nt) return nt.err();
        auto cm = material("impostor.bake." + md.name, textured, glm::vec4(glm::vec3(md.diffuse), 1.0f), {{*base, trilinear}});
        if (!cm) return cm.err();
        colours.push_back(*cm);
        auto sm = material("impostor.bake.surface." + md.name, surface, glm::vec4(md.metallic, md.roughness, 0.0f, md.occlusion_strength),
                           {{*mr, trilinear}, {*occlusion, trilinear}});
        if (!sm) return sm.err();
        surfaces.push_back(*sm);
        // The normals as the normal texture turns them.
        auto nm = material("impostor.bake.normals." + md.name, mapped, glm::vec4(0.0f, 0.0f, md.normal_scale, 0.0f), {{*nt, trilinear}});
        if (!nm) return nm.err();
        normals.push_back(*nm);
    }
    auto normal_material = material("impostor.bake.normals", *normal, glm::vec4(0.0f));
    if (!normal_material) return normal_material.err();
    std::vector<material_handle> per_submesh, normals_only, surface_of;
    for (const submesh_data& sm : m.submeshes) {
        per_submesh.push_back(colours[sm.material]);
        normals_only.push_back(pbr ? normals[sm.material] : *normal_material);
        if (pbr) surface_of.push_back(surfaces[sm.material]);
    }
    auto albedo_mesh = db.add_mesh(m, per_submesh);
    if (!albedo_mesh) return albedo_mesh.err();
    auto normal_mesh = db.add_mesh(m, normals_only);
    if (!normal_mesh) return normal_mesh.err();
    std::vector<std::pair<render_target_handle, mesh_handle>> frames = {{out.albedo_target_, *albedo_mesh}, {out.normal_target_, *normal_mesh}};
    if (pbr) {
        auto surface_mesh = db.add_mesh(m, surface_of);
        if (!surface_mesh) return surface_mesh.err();
        frames.emplace_back(out.surface_target_, *surface_mesh);
    }

    // One frame per atlas: a pass per view, each into its tile, looking at the middle of the
    // axis from its direction with an orthographic camera that frames the quad.
    float radius = 0.0f;
    for (const glm::vec3& p : m.positions) radius = std::max(radius, glm::length(p - glm::vec3(0, centre, 0)));
    const float distance = 2.0f * radius + 1.0f;
    for (auto [target, mesh] : frames) {
        renderer r(b, db);  // every pass draws into its tile of the atlas, at its own size
        r.set_threads(1);
        if (!r.submit(instance(mesh, glm::mat4(1.0f)))) return make_error(log_code::invalid_argument, "impostor: mesh not drawable");
        for (std::uint32_t row = 0; row < o.elevations; ++row)
            for (std::uint32_t k = 0; k < o.views; ++k) {
                auto pass = std::make_unique<default_pass>("impostor.view" + std::to_string(row) + "." + std::to_string(k));
                pass->target = target;
                pass->target_size = {width, height};
                pass->viewport = {int(k * o.tile_width), int(row * o.tile_height), int(o.tile_width), int(o.tile_height)};
                pass->clear_color = glm::vec4(0.0f);
                // The first view clears the atlas; each later one the depth only (its colour tile
                // is still empty).
                pass->clear_flags = row == 0 && k == 0 ? clear_color_bit | clear_depth_bit : clear_depth_bit;
                const glm::vec3 axis(0.0f, centre, 0.0f);
                pass->camera.look_at(axis + view_direction(k, row) * distance, axis);
                pass->camera.set_orthographic(-half_width, half_width, lo, hi, 0.01f, 2.0f * distance);
                r.add_pass(std::move(pass));
            }
        if (status st = r.render(); !st) return make_error(st.err().code, "impostor: baking '" + in.name + "': " + st.err().message);
    }
    return out;
}

impostor_atlas::impostor_atlas(impostor_atlas&& other) noexcept
    : backend_(other.backend_), albedo_target_(other.albedo_target_), normal_target_(other.normal_target_),
      surface_target_(other.surface_target_), albedo_texture_(other.albedo_texture_), normal_texture_(other.normal_texture_),
      surface_texture_(other.surface_texture_), views_(other.views_), elevations_(other.elevations_), step_(other.step_),
      centre_(other.centre_), quad_(std::move(other.quad_)) {
    other.albedo_target_ = other.normal_target_ = other.surface_target_ = {};
}

impostor_atlas::~impostor_atlas() {
    for (render_target_handle t : {albedo_target_, normal_target_, surface_target_})
        if (t.valid()) (void)backend_->destroy(t);
}

pipeline_desc impostor_atlas::pipeline() const {
    return {.name = quad_.name, .program = surface_texture_.valid() ? "impostor_pbr" : "impostor", .format = interleaved_format(quad_),
            .cull = cull_mode::back};
}

parameter_block_desc impostor_atlas::parameters(const glm::vec3& towards_light, float ambient) const {
    parameter_block_desc pd{.name = quad_.name};
    const glm::vec4 constants[2] = {glm::vec4(glm::normalize(towards_light), ambient),
                                    glm::vec4(float(views_), centre_, float(elevations_), step_)};
    pd.set_constants(constants);
    const sampler_desc clamped{.filter = texture_filter::linear, .repeat = false};
    pd.textures = {{albedo_texture_, clamped}, {normal_texture_, clamped}};
    return pd;
}

parameter_block_desc impostor_atlas::parameters(const pbr_lighting& light) const {
    parameter_block_desc pd{.name = quad_.name};
    const glm::vec4 constants[5] = {glm::vec4(glm::normalize(light.towards_sun), light.sun_intensity), glm::vec4(light.sun_color, 0.0f),
                                    glm::vec4(light.sky, 0.0f), glm::vec4(light.ground, 0.0f),
                                    glm::vec4(float(views_), centre_, float(elevations_), step_)};
    pd.set_constants(constants);
    const sampler_desc clamped{.filter = texture_filter::linear, .repeat = false};
    pd.textures = {{albedo_texture_, clamped}, {normal_texture_, clamped}, {surface_texture_, clamped}};
    return pd;
}

}  // namespace pace
