/// \file
/// The metallic-roughness program family (shaders/pbr.frag, pbr.vert, skinned_pbr.vert) made
/// ready for a mesh: its materials' textures uploaded (base colour and emissive as sRGB, the
/// others linear, with mipmaps; a slot a material leaves empty takes a 1x1 texture that changes
/// nothing), a parameter block each, and a pipeline per state the materials need (alpha blend,
/// double-sided), added to the scene database as materials. The light is the scene's: one sun
/// and a hemisphere ambient.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "pace/device/backend.hpp"
#include "pace/frame/scene_database.hpp"

namespace pace {

/// The sun and the hemisphere the metallic-roughness programs light by (linear values).
struct pbr_lighting {
    glm::vec3 towards_sun{0.4f, 0.8f, 0.45f};  ///< normalized when used
    glm::vec3 sun_color{1.0f, 0.98f, 0.95f};  ///< the sun's colour
    float sun_intensity = 2.6f;  ///< a white Lambert surface facing the sun reflects intensity / pi
    glm::vec3 sky{0.32f, 0.36f, 0.42f};  ///< the ambient light from straight above
    glm::vec3 ground{0.18f, 0.17f, 0.15f};  ///< from straight below
};

/// The material block of pbr.frag, std140, as the program declares it.
struct pbr_constants {
    glm::vec4 base_color;       ///< baseColorFactor (linear)
    glm::vec4 factors;          ///< metallic, roughness, normal scale, occlusion strength
    glm::vec4 emissive;         ///< emissive (rgb, linear), alpha cutoff
    glm::vec4 light_direction;  ///< towards the sun (unit), sun intensity
    glm::vec4 light_color;      ///< sun colour, alpha mode (0 opaque, 1 mask, 2 blend)
    glm::vec4 sky;              ///< hemisphere above, 1 when double-sided
    glm::vec4 ground;           ///< hemisphere below, 0
};
/// The constants of `md` under `light`.
pbr_constants pbr_constants_of(const material_data& md, const pbr_lighting& light);

/// Gives a mesh what the metallic-roughness programs read: texture coordinates (zeros) and
/// tangents (fill_tangents, from the normals; any perpendicular without coordinates) where it
/// has none. Normals must be there.
void prepare_for_pbr(mesh_data& mesh);

/// A mesh's metallic-roughness materials and the backend objects they draw with; the objects are
/// destroyed with it (the database's materials must not be drawn after).
class pbr_materials {
public:
    /// How the materials are made.
    struct options {
        std::string name = "pbr";  ///< prefix of every object's debug label
        vertex_format format{};  ///< the uploaded mesh's format (interleaved_format of a prepared mesh)
        texture_handle palette{};  ///< a skinned mesh's bone palette: drawn with skinned_pbr
        texture_handle morphs{};  ///< with a palette, its morph deltas (bake_morph_deltas); {}: none
        pbr_lighting light{};  ///< the light
    };
    /// `materials` (a prepared mesh's, prepare_for_pbr, or any others drawn over its format), in
    /// their order, added to `db`.
    static result<std::unique_ptr<pbr_materials>> create(backend& b, scene_database& db, std::span<const material_data> materials,
                                                         const options& o);
    ~pbr_materials();
    pbr_materials(const pbr_materials&) = delete;
    pbr_materials& operator=(const pbr_materials&) = delete;

    /// One per mesh material, for scene_database::add_mesh (by submesh: per_submesh()).
    const std::vector<material_handle>& materials() const { return materials_; }
    /// The material of each of `mesh`'s submeshes.
    std::vector<material_handle> per_submesh(const mesh_data& mesh) const;

private:
    explicit pbr_materials(backend& b) : backend_(b) {}
    backend& backend_;
    std::vector<texture_handle> textures_;
    std::vector<parameter_block_handle> parameters_;
    std::vector<pipeline_handle> pipelines_;
    std::vector<material_handle> materials_;
};

}  // namespace pace
