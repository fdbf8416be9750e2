/// \file
/// Impostors: a mesh baked at load time into atlases of views around its vertical axis, drawn
/// far away as one camera-facing quad per instance (shaders/impostor.vert).
/// 
/// bake renders the mesh with Pace's own renderer and passes: one orthographic view per
/// direction (view k from azimuth 2πk/views, view 0 from the front, +Z; row r from elevation
/// r·elevation_step above the horizon), each into its tile of two atlases, views side by side
/// and rows one above the other: albedo (the materials' colours, alpha = coverage) and
/// model-space normals (so far instances are lit by the scene's light as they turn). The quad
/// it returns spans the mesh's silhouette from any of those directions, in the mesh's units,
/// about the centre of its height (centre_height()).
#pragma once

#include "pace/device/backend.hpp"
#include "pace/frame/mesh.hpp"
#include "pace/base/result.hpp"

namespace pace {

/// How an impostor atlas is baked: the views around the model and their resolution.
struct impostor_options {
    std::uint32_t views = 8;  ///< around +Y, 1 to 64
    std::uint32_t elevations = 1;         ///< rows, from the horizon up, 1 to 8
    float elevation_step = 0.2094395f;    ///< radians between rows (12 degrees)
    /// one view's tile, texels @{
    std::uint32_t tile_width = 64, tile_height = 128;
    /// @}
    /// Bake for the metallic-roughness programs: the albedo is each material's base colour times
    /// its texture (linear), and a third atlas holds metallic, roughness and occlusion
    /// (impostor_surface), the normal atlas the normals as the normal textures turn them
    /// (impostor_pbr_normal), and impostor_pbr lights the texel as pbr.frag lights the mesh.
    /// Emissive textures are not baked.
    bool metallic_roughness = false;
};

struct pbr_lighting;

/// A model drawn from several directions into one texture, for far levels drawn as quads.
class impostor_atlas {
public:
    /// `mesh`: positions, normals (filled in if missing) and its materials' diffuse colours.
    static result<impostor_atlas> bake(backend& b, const mesh_data& mesh, const impostor_options& options = {});

    /// Takes the other's textures; it holds none after.
    impostor_atlas(impostor_atlas&& other) noexcept;
    impostor_atlas& operator=(impostor_atlas&&) = delete;
    impostor_atlas(const impostor_atlas&) = delete;
    ~impostor_atlas();

    /// The colour atlas (RGBA8, alpha: coverage).
    texture_handle albedo() const { return albedo_texture_; }
    /// The normal atlas (view-space normals packed to RGBA8).
    texture_handle normals() const { return normal_texture_; }
    /// The surface atlas of a metallic-roughness bake (metallic, roughness, occlusion, coverage); {} otherwise.
    texture_handle surface() const { return surface_texture_; }
    /// Views around the model per row.
    std::uint32_t views() const { return views_; }
    /// Rows of views, from the horizon up.
    std::uint32_t elevations() const { return elevations_; }
    /// The quad: corners (x across, y up, z 0, about the point centre_height() up the mesh's
    /// axis) and uvs (0..1 over one tile), two triangles counter-clockwise towards +Z.
    const mesh_data& quad() const { return quad_; }
    /// How far up the mesh's axis the quad's centre is.
    float centre_height() const { return centre_; }
    /// The pipeline and parameter block an impostor material needs: the "impostor" program
    /// over the quad's format, and constants (light direction and ambient, then the view count)
    /// with both atlases bound, sampled linearly, clamped.
    pipeline_desc pipeline() const;
    /// The constants and textures of an impostor material lit from `towards_light` with `ambient`.
    parameter_block_desc parameters(const glm::vec3& towards_light, float ambient) const;
    /// A metallic-roughness bake's (impostor_pbr) under `light`, as pbr_materials lights the mesh.
    parameter_block_desc parameters(const pbr_lighting& light) const;

private:
    explicit impostor_atlas(backend& b) : backend_(&b) {}
    backend* backend_;
    render_target_handle albedo_target_, normal_target_, surface_target_;
    texture_handle albedo_texture_, normal_texture_, surface_texture_;
    std::uint32_t views_ = 0, elevations_ = 1;
    float step_ = 0.0f, centre_ = 0.0f;
    mesh_data quad_;
};

}  // namespace pace
