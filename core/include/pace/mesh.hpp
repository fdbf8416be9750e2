// Meshes: CPU-side mesh_data as imported or generated, and the uploaded mesh of the scene
// database (one set of vertex buffers, submeshes with their own index range and material).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "pace/bounding_sphere.hpp"
#include "pace/resource_handles.hpp"
#include "pace/vertex_format.hpp"

namespace pace {

struct material_data {
    std::string name;
    glm::vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};
    std::string diffuse_texture;  // MTL map_Kd: a path (beside the OBJ when relative there), empty if none
};

struct submesh_data {
    std::uint32_t first_index = 0;
    std::uint32_t index_count = 0;
    std::uint32_t material = 0;  // index into mesh_data::materials
};

// Geometry on the CPU: attribute arrays (normals and uvs may be empty) and 32-bit indices.
struct mesh_data {
    std::string name;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> uvs;
    std::vector<std::uint32_t> indices;
    std::vector<submesh_data> submeshes;
    std::vector<material_data> materials;
};

struct submesh {
    std::uint32_t first_index = 0;
    std::uint32_t index_count = 0;
    std::int32_t base_vertex = 0;
    material_handle material;
    bounding_sphere bounds;
};

// An uploaded mesh. Vertex streams follow `format`; streams may share one buffer at offsets.
struct mesh {
    std::string name;
    vertex_format format;
    std::array<buffer_handle, vertex_format::max_streams> vertex_buffers{};
    std::array<std::uint64_t, vertex_format::max_streams> vertex_offsets{};
    buffer_handle index_buffer;
    std::uint64_t index_offset = 0;
    pace::index_type index_type = pace::index_type::u32;
    std::vector<submesh> submeshes;
    bounding_sphere bounds;
};

}  // namespace pace
