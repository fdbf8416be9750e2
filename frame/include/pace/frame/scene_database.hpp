/// \file
/// The scene database: static meshes and materials, created at load time and uploaded once
/// through the backend. Render jobs refer to its objects by handle.
#pragma once

#include <span>

#include "pace/device/backend.hpp"
#include "pace/frame/material.hpp"
#include "pace/frame/mesh.hpp"

namespace pace {

/// A mesh whose buffers the caller already made (any vertex format, u16 or u32 indices).
struct mesh_desc {
    std::string name{};  ///< debug label
    vertex_format format{};  ///< the vertex streams' attributes
    std::array<buffer_handle, vertex_format::max_streams> vertex_buffers{};  ///< per stream, its buffer
    std::array<std::uint64_t, vertex_format::max_streams> vertex_offsets{};  ///< per stream, bytes into its buffer
    buffer_handle index_buffer{};  ///< the indices
    std::uint64_t index_offset = 0;  ///< bytes into the index buffer
    pace::index_type index_type = pace::index_type::u32;  ///< u16 or u32
    std::vector<submesh> submeshes{};  ///< bounds of each submesh: filled in by the caller
};

/// The interleaved format add_mesh(mesh_data) uploads: position, then normal and uv where present.
vertex_format interleaved_format(const mesh_data& data);

/// Meshes and materials behind generation-checked handles.
class scene_database {
public:
    /// A database whose meshes and materials live on `b`.
    explicit scene_database(backend& b) : backend_(b) {}
    ~scene_database();
    scene_database(const scene_database&) = delete;
    scene_database& operator=(const scene_database&) = delete;

    /// Adds a material; its passes' pipelines and blocks must be live.
    result<material_handle> add_material(material_desc desc);

    /// Uploads mesh_data as one interleaved stream (position, then normal and uv where present)
    /// with 32-bit indices. submesh_materials[i] is the material of submesh i (one entry per
    /// submesh, or a single entry for all).
    result<mesh_handle> add_mesh(const mesh_data& data, std::span<const material_handle> submesh_materials);
    /// Adds a mesh; every submesh's material must fit its format.
    result<mesh_handle> add_mesh(mesh_desc desc);

    /// New passes for a material (its parameters after a configuration reload). Its contexts
    /// must stay the same: submitted jobs cache them, so a change would go unseen.
    status set_passes(material_handle h, std::vector<material_pass> passes);

    /// Whether `material` can draw `format`: every attribute its passes' pipelines read is in the
    /// mesh, at the same place (a program reading normals of a mesh without them is an error, not
    /// zeros or garbage). `mesh_name` names the mesh in the message.
    status check_fits(const vertex_format& format, const std::string& mesh_name, material_handle material) const;
    status remove(mesh_handle h);     ///< destroys its buffers when add_mesh(mesh_data) made them
    /// Removes a material; the jobs naming it are skipped from then on.
    status remove(material_handle h);

    /// The mesh `h` names, or null when it is not live.
    const mesh* get(mesh_handle h) const { return meshes_.get(h); }
    /// The material `h` names, or null when it is not live.
    const material* get(material_handle h) const { return materials_.get(h); }
    /// Whether `h` names a live mesh.
    handle_state state(mesh_handle h) const { return meshes_.state(h); }
    /// Whether `h` names a live material.
    handle_state state(material_handle h) const { return materials_.state(h); }

    /// The backend its meshes and materials live on.
    backend& get_backend() const { return backend_; }

private:
    backend& backend_;
    handle_pool<mesh, mesh_tag> meshes_;
    std::vector<std::uint32_t> owned_;  ///< mesh indices whose buffers this database created
    handle_pool<material, material_tag> materials_;
    std::uint32_t next_material_id_ = 0;
};

}  // namespace pace
