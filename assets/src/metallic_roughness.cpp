#include "pace/assets/metallic_roughness.hpp"

#include <array>
#include <map>

#include "pace/assets/mesh_tangents.hpp"
#include "pace/base/image.hpp"

namespace pace {

pbr_constants pbr_constants_of(const material_data& md, const pbr_lighting& light) {
    const float mode = md.alpha_mode == alpha_mode::mask ? 1.0f : md.alpha_mode == alpha_mode::blend ? 2.0f : 0.0f;
    return {.base_color = md.diffuse,
            .factors = {md.metallic, md.roughness, md.normal_scale, md.occlusion_strength},
            .emissive = {md.emissive, md.alpha_cutoff},
            .light_direction = {glm::normalize(light.towards_sun), light.sun_intensity},
            .light_color = {light.sun_color, mode},
            .sky = {light.sky, md.double_sided ? 1.0f : 0.0f},
            .ground = {light.ground, 0.0f}};
}

void prepare_for_pbr(mesh_data& mesh) {
    const std::size_t n = mesh.positions.size();
    const bool had_uvs = mesh.uvs.size() == n;
    if (!had_uvs) mesh.uvs.assign(n, glm::vec2(0.0f));
    if (mesh.tangents.size() == n) return;
    if (had_uvs) {
        fill_tangents(mesh);
        return;
    }
    // No coordinates: the normal texture cannot apply, any frame will do.
    mesh.tangents.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 nn = mesh.normals[i];
        const glm::vec3 axis = std::fabs(nn.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        mesh.tangents[i] = glm::vec4(glm::normalize(glm::cross(axis, nn)), 1.0f);
    }
}

result<std::unique_ptr<pbr_materials>> pbr_materials::create(backend& b, scene_database& db, std::span<const material_data> materials,
                                                             const options& o) {
    std::unique_ptr<pbr_materials> out(new pbr_materials(b));
    const bool skinned = o.palette.valid();
    // The 1x1 textures of empty slots: white (base colour, metallic-roughness, occlusion,
    // emissive: the factors alone) and the flat normal.
    auto solid = [&](const char* what, std::array<std::uint8_t, 4> texel, texture_format f) -> result<texture_handle> {
        auto t = b.create_texture({.name = o.name + "." + what, .width = 1, .height = 1, .format = f,
                                   .pixels = std::as_bytes(std::span(texel))});
        if (t) out->textures_.push_back(*t);
        return t;
    };
    auto white_srgb = solid("white_srgb", {255, 255, 255, 255}, texture_format::srgb8_alpha8);
    if (!white_srgb) return white_srgb.err();
    auto white = solid("white", {255, 255, 255, 255}, texture_format::rgba8);
    if (!white) return white.err();
    auto flat = solid("flat_normal", {128, 128, 255, 255}, texture_format::rgba8);
    if (!flat) return flat.err();
    // A skinned mesh without morph targets binds deltas that say so (texel 0: no targets).
    texture_handle morphs = o.morphs;
    if (skinned && !morphs.valid()) {
        const glm::vec4 none(0.0f);
        auto t = b.create_texture({.name = o.name + ".no_morph_targets", .width = 1, .height = 1, .format = texture_format::rgba32f,
                                   .pixels = std::as_bytes(std::span(&none, 1))});
        if (!t) return t.err();
        out->textures_.push_back(morphs = *t);
    }
    // Each image once, however many materials and slots name it (in its slot's encoding).
    std::map<std::pair<const image_rgba8*, bool>, texture_handle> uploaded;
    auto texture = [&](const std::shared_ptr<const image_rgba8>& image, bool srgb, texture_handle fallback,
                       const std::string& what) -> result<texture_handle> {
        if (!image) return fallback;
        const auto key = std::make_pair(image.get(), srgb);
        if (auto it = uploaded.find(key); it != uploaded.end()) return it->second;
        auto t = b.create_texture({.name = o.name + "." + what, .width = image->width, .height = image->height,
                                   .format = srgb ? texture_format::srgb8_alpha8 : texture_format::rgba8,
                                   .generate_mipmaps = true, .pixels = std::as_bytes(std::span(image->pixels))});
        if (!t) return t.err();
        out->textures_.push_back(*t);
        uploaded.emplace(key, *t);
        return *t;
    };
    // A pipeline per (blend, double-sided) the materials need.
    std::map<std::pair<bool, bool>, pipeline_handle> pipelines;
    auto pipeline = [&](bool blend, bool two_sided) -> result<pipeline_handle> {
        if (auto it = pipelines.find({blend, two_sided}); it != pipelines.end()) return it->second;
        auto p = b.create_pipeline({.name = o.name + (blend ? ".blend" : "") + (two_sided ? ".two_sided" : ""),
                                    .program = skinned ? "skinned_pbr" : "pbr",
                                    .format = o.format,
                                    .instance_inputs = skinned ? instance_input::all : instance_input::standard,
                                    .cull = two_sided ? cull_mode::none : cull_mode::back,
                                    .depth_write = !blend,
                                    .blend = blend ? blend_mode::alpha : blend_mode::opaque});
        if (!p) return p.err();
        out->pipelines_.push_back(*p);
        pipelines.emplace(std::make_pair(blend, two_sided), *p);
        return *p;
    };
    for (std::size_t i = 0; i < materials.size(); ++i) {
        const material_data& md = materials[i];
        const std::string name = o.name + "." + (md.name.empty() ? "material" + std::to_string(i) : md.name);
        auto base = texture(md.diffuse_image, true, *white_srgb, md.name + ".base_color");
        if (!base) return base.err();
        auto mr = texture(md.metallic_roughness_image, false, *white, md.name + ".metallic_roughness");
        if (!mr) return mr.err();
        auto normal = texture(md.normal_image, false, *flat, md.name + ".normal");
        if (!normal) return normal.err();
        auto occlusion = texture(md.occlusion_image, false, *white, md.name + ".occlusion");
        if (!occlusion) return occlusion.err();
        auto emissive = texture(md.emissive_image, true, *white_srgb, md.name + ".emissive");
        if (!emissive) return emissive.err();
        const bool blend = md.alpha_mode == alpha_mode::blend;
        auto p = pipeline(blend, md.double_sided);
        if (!p) return p.err();
        parameter_block_desc pd{.name = name};
        pd.set_constants(pbr_constants_of(md, o.light));
        const sampler_desc trilinear{.filter = texture_filter::linear_mipmap, .repeat = true};
        pd.textures = {{*base, trilinear}, {*mr, trilinear}, {*normal, trilinear}, {*occlusion, trilinear}, {*emissive, trilinear}};
        if (skinned) {
            pd.textures.push_back({o.palette, {.filter = texture_filter::nearest, .repeat = false}});
            pd.textures.push_back({morphs, {.filter = texture_filter::nearest, .repeat = false}});
        }
        auto params = b.create_parameter_block(pd);
        if (!params) return params.err();
        out->parameters_.push_back(*params);
        auto m = db.add_material({.name = name, .passes = {{*p, *params}}, .translucent = blend});
        if (!m) return m.err();
        out->materials_.push_back(*m);
    }
    return out;
}

std::vector<material_handle> pbr_materials::per_submesh(const mesh_data& mesh) const {
    std::vector<material_handle> out;
    for (const submesh_data& sm : mesh.submeshes) out.push_back(sm.material < materials_.size() ? materials_[sm.material] : material_handle{});
    return out;
}

pbr_materials::~pbr_materials() {
    for (parameter_block_handle p : parameters_) (void)backend_.destroy(p);
    for (pipeline_handle p : pipelines_) (void)backend_.destroy(p);
    for (texture_handle t : textures_) (void)backend_.destroy(t);
}

}  // namespace pace
