/// \file
/// Meshes: CPU-side mesh_data as imported or generated, and the uploaded mesh of the scene
/// database (one set of vertex buffers, submeshes with their own index range and material).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "pace/frame/bounding_sphere.hpp"
#include "pace/base/resource_handles.hpp"
#include "pace/device/vertex_format.hpp"

namespace pace {

struct image_rgba8;

/// How a material's alpha is read (glTF's alphaMode): ignored, a cutoff, or blended over.
enum class alpha_mode : std::uint8_t { opaque, mask, blend };

/// A material as an importer reads it: a colour and an optional texture, and glTF's
/// metallic-roughness parameters (an OBJ material keeps their defaults: a rough dielectric).
/// Images are decoded, rows bottom first as Pace keeps images; colour images (base colour,
/// emissive) hold sRGB-encoded texels, the others linear ones.
struct material_data {
    std::string name{};  ///< as the file names it
    glm::vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};  ///< MTL Kd, glTF baseColorFactor (linear)
    std::string diffuse_texture{};  ///< MTL map_Kd: a path (beside the OBJ when relative there), empty if none
    /// The texture already decoded (a glTF's baseColorTexture): used instead of diffuse_texture when set.
    std::shared_ptr<const image_rgba8> diffuse_image{};

    float metallic = 0.0f;  ///< metallicFactor
    float roughness = 1.0f;  ///< roughnessFactor (perceptual: the GGX alpha is its square)
    std::shared_ptr<const image_rgba8> metallic_roughness_image{};  ///< roughness in G, metallic in B
    std::shared_ptr<const image_rgba8> normal_image{};  ///< tangent-space normals, (n + 1) / 2
    float normal_scale = 1.0f;  ///< the normal texture's x and y scaled by it
    std::shared_ptr<const image_rgba8> occlusion_image{};  ///< ambient occlusion in R
    float occlusion_strength = 1.0f;  ///< 0: no occlusion, 1: the texture's
    glm::vec3 emissive{0.0f};  ///< emissiveFactor times KHR_materials_emissive_strength (linear)
    std::shared_ptr<const image_rgba8> emissive_image{};  ///< emissiveTexture (sRGB)
    pace::alpha_mode alpha_mode = pace::alpha_mode::opaque;  ///< alphaMode
    float alpha_cutoff = 0.5f;  ///< alphaCutoff, for alpha_mode::mask
    bool double_sided = false;  ///< doubleSided: both faces drawn, the back's normal flipped
    bool metallic_roughness = false;  ///< read from a glTF material: drawn with the metallic-roughness programs
    /// On a mesh attached to a joint of a skinned mesh (a hat, a bag, a sword): material variants
    /// may leave it out (crowd_model::hidden).
    bool attachment = false;
};

/// A submesh as an importer reads it: its index range and material.
struct submesh_data {
    std::uint32_t first_index = 0;  ///< in mesh_data::indices
    std::uint32_t index_count = 0;  ///< indices, a multiple of 3
    std::uint32_t material = 0;  ///< index into mesh_data::materials
};

/// Geometry on the CPU: attribute arrays (normals, uvs, joints and weights may be empty) and
/// 32-bit indices. A skinned mesh's vertices name four joints of its skeleton each, with weights
/// that sum to 1; `pose_points` are points its animations reach beyond the bind pose (the
/// skinned vertices of every baked frame, say), which its bounds include so culling never drops
/// an arm that swings out.
struct mesh_data {
    std::string name{};  ///< as the file names it
    std::vector<glm::vec3> positions{};  ///< one per vertex
    std::vector<glm::vec3> normals{};  ///< one per vertex, or none
    std::vector<glm::vec2> uvs{};  ///< one per vertex, or none
    std::vector<glm::u16vec4> joints{};  ///< one per vertex (a skinned mesh's), or none
    std::vector<glm::vec4> weights{};  ///< one per vertex (a skinned mesh's), or none
    /// One per vertex (a normal-mapped mesh's), or none: the tangent (xyz, unit, perpendicular to
    /// the normal) and the bitangent's sign (w), bitangent = w * cross(normal, tangent).
    std::vector<glm::vec4> tangents{};
    std::vector<glm::vec3> pose_points{};  ///< points the animations reach, for the bounds
    /// One morph target (a glTF mesh's "targets"): a position and a normal delta per vertex
    /// (zeros where it leaves a vertex alone), added times the target's weight before skinning.
    struct morph_target {
        std::vector<glm::vec3> positions{};  ///< one per vertex
        std::vector<glm::vec3> normals{};    ///< one per vertex
    };
    std::vector<morph_target> morph_targets{};  ///< the mesh's morph targets, or none
    std::vector<std::uint32_t> indices{};  ///< three per triangle, counter-clockwise
    std::vector<submesh_data> submeshes{};  ///< index ranges, each with its material
    std::vector<material_data> materials{};  ///< the materials submeshes name
};

/// A submesh of a database mesh: its index range and its material.
struct submesh {
    std::uint32_t first_index = 0;  ///< in the mesh's index buffer
    std::uint32_t index_count = 0;  ///< indices, a multiple of 3
    std::int32_t base_vertex = 0;  ///< added to each index
    material_handle material{};  ///< what it is drawn with
    bounding_sphere bounds{};  ///< its vertices' sphere, in the mesh's space
};

/// An uploaded mesh. Vertex streams follow `format`; streams may share one buffer at offsets.
struct mesh {
    std::string name{};  ///< debug label
    vertex_format format{};  ///< the vertex streams' attributes
    std::array<buffer_handle, vertex_format::max_streams> vertex_buffers{};  ///< per stream, its buffer
    std::array<std::uint64_t, vertex_format::max_streams> vertex_offsets{};  ///< per stream, bytes into its buffer
    buffer_handle index_buffer{};  ///< the indices
    std::uint64_t index_offset = 0;  ///< bytes into the index buffer
    pace::index_type index_type = pace::index_type::u32;  ///< u16 or u32
    std::vector<submesh> submeshes{};  ///< index ranges, each with its material
    bounding_sphere bounds{};  ///< all vertices' sphere, in the mesh's space
};

}  // namespace pace
