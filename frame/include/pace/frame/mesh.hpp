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

/// A material as an importer reads it: a colour and an optional texture.
struct material_data {
    std::string name{};  ///< as the file names it
    glm::vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};  ///< MTL Kd, glTF baseColorFactor
    std::string diffuse_texture{};  ///< MTL map_Kd: a path (beside the OBJ when relative there), empty if none
    /// The texture already decoded (a glTF's baseColorTexture, rows bottom first as Pace keeps
    /// images): used instead of diffuse_texture when set.
    std::shared_ptr<const image_rgba8> diffuse_image{};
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
    std::vector<glm::vec3> pose_points{};  ///< points the animations reach, for the bounds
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
