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
    std::string name{};
    glm::vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};
    std::string diffuse_texture{};  ///< MTL map_Kd: a path (beside the OBJ when relative there), empty if none
    /// The texture already decoded (a glTF's baseColorTexture, rows bottom first as Pace keeps
    /// images): used instead of diffuse_texture when set.
    std::shared_ptr<const image_rgba8> diffuse_image{};
};

/// A submesh as an importer reads it: its index range and material.
struct submesh_data {
    std::uint32_t first_index = 0;
    std::uint32_t index_count = 0;
    std::uint32_t material = 0;  ///< index into mesh_data::materials
};

/// Geometry on the CPU: attribute arrays (normals, uvs, joints and weights may be empty) and
/// 32-bit indices. A skinned mesh's vertices name four joints of its skeleton each, with weights
/// that sum to 1; `pose_points` are points its animations reach beyond the bind pose (the
/// skinned vertices of every baked frame, say), which its bounds include so culling never drops
/// an arm that swings out.
struct mesh_data {
    std::string name{};
    std::vector<glm::vec3> positions{};
    std::vector<glm::vec3> normals{};
    std::vector<glm::vec2> uvs{};
    std::vector<glm::u16vec4> joints{};
    std::vector<glm::vec4> weights{};
    std::vector<glm::vec3> pose_points{};
    std::vector<std::uint32_t> indices{};
    std::vector<submesh_data> submeshes{};
    std::vector<material_data> materials{};
};

/// A submesh of a database mesh: its index range and its material.
struct submesh {
    std::uint32_t first_index = 0;
    std::uint32_t index_count = 0;
    std::int32_t base_vertex = 0;
    material_handle material{};
    bounding_sphere bounds{};
};

/// An uploaded mesh. Vertex streams follow `format`; streams may share one buffer at offsets.
struct mesh {
    std::string name{};
    vertex_format format{};
    std::array<buffer_handle, vertex_format::max_streams> vertex_buffers{};
    std::array<std::uint64_t, vertex_format::max_streams> vertex_offsets{};
    buffer_handle index_buffer{};
    std::uint64_t index_offset = 0;
    pace::index_type index_type = pace::index_type::u32;
    std::vector<submesh> submeshes{};
    bounding_sphere bounds{};
};

}  // namespace pace
