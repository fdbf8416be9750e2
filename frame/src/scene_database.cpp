#include "pace/frame/scene_database.hpp"

#include <algorithm>
#include <cstring>

namespace pace {

vertex_format interleaved_format(const mesh_data& data) {
    // In this order: position, normal, uv, joints, weights, tangent (those the data has for every vertex).
    vertex_format f;
    std::uint32_t offset = 0;
    auto add = [&](vertex_semantic s, vertex_type t, std::size_t count) {
        if (s != vertex_semantic::position && count != data.positions.size()) return;
        f.attributes.push_back({s, t, offset, 0});
        offset += size_of(t);
    };
    add(vertex_semantic::position, vertex_type::float3, data.positions.size());
    add(vertex_semantic::normal, vertex_type::float3, data.normals.size());
    add(vertex_semantic::uv, vertex_type::float2, data.uvs.size());
    const bool skinned = data.joints.size() == data.positions.size() && data.weights.size() == data.positions.size();
    add(vertex_semantic::joints, vertex_type::uint16x4, skinned ? data.joints.size() : 0);
    add(vertex_semantic::weights, vertex_type::float4, skinned ? data.weights.size() : 0);
    add(vertex_semantic::tangent, vertex_type::float4, data.tangents.size());
    f.strides[0] = offset;
    return f;
}

scene_database::~scene_database() {
    std::vector<mesh_handle> all;
    meshes_.for_each([&](mesh_handle h, mesh&) { all.push_back(h); });
    for (mesh_handle h : all) (void)remove(h);
}

result<material_handle> scene_database::add_material(material_desc desc) {
    if (desc.passes.empty()) return make_error(log_code::invalid_argument, "material '" + desc.name + "': no passes");
    if (next_material_id_ > 0xffff)
        return make_error(log_code::out_of_range, "material '" + desc.name + "': more than 65536 materials");
    std::uint8_t contexts = 0;
    for (const material_pass& p : desc.passes) {
        if (p.context >= material_context::count)
            return make_error(log_code::invalid_argument, "material '" + desc.name + "': unknown material context " +
                                                              std::to_string(p.context));
        contexts |= material_context::bit(p.context);
    }
    material m{std::move(desc.name), std::move(desc.passes), desc.translucent,
               static_cast<std::uint16_t>(next_material_id_++), contexts};
    return materials_.insert(std::move(m));
}

status scene_database::set_passes(material_handle h, std::vector<material_pass> passes) {
    material* m = materials_.get(h);
    if (!m) return make_error(log_code::stale_handle, "set_passes: material handle is not live");
    std::uint8_t contexts = 0;
    for (const material_pass& p : passes)
        contexts |= p.context < material_context::count ? material_context::bit(p.context) : 0xff;
    if (passes.empty() || contexts != m->contexts)
        return make_error(log_code::invalid_argument, "material '" + m->name + "': new passes must keep its material contexts");
    m->passes = std::move(passes);
    return {};
}

result<mesh_handle> scene_database::add_mesh(const mesh_data& data, std::span<const material_handle> mats) {
    if (data.positions.empty() || data.indices.empty() || data.submeshes.empty())
        return make_error(log_code::invalid_argument, "mesh '" + data.name + "': no geometry");
    if (mats.size() != 1 && mats.size() != data.submeshes.size())
        return make_error(log_code::invalid_argument, "mesh '" + data.name + "': " + std::to_string(mats.size()) +
                                                          " materials for " + std::to_string(data.submeshes.size()) +
                                                          " submeshes");
    for (std::uint32_t i : data.indices)
        if (i >= data.positions.size())
            return make_error(log_code::out_of_range, "mesh '" + data.name + "': index " + std::to_string(i) +
                                                          " past the last vertex");
    if (data.joints.size() != data.weights.size())
        return make_error(log_code::invalid_argument, "mesh '" + data.name + "': " + std::to_string(data.joints.size()) +
                                                          " joint sets for " + std::to_string(data.weights.size()) + " weight sets");
    const vertex_format format = interleaved_format(data);
    const std::uint32_t stride = format.strides[0];

    std::vector<std::byte> vertices(std::size_t(stride) * data.positions.size());
    for (const vertex_attribute& a : format.attributes) {
        const void* from = nullptr;
        for (std::size_t i = 0; i < data.positions.size(); ++i) {
            switch (a.semantic) {
                case vertex_semantic::position: from = &data.positions[i]; break;
                case vertex_semantic::normal: from = &data.normals[i]; break;
                case vertex_semantic::uv: from = &data.uvs[i]; break;
                case vertex_semantic::joints: from = &data.joints[i]; break;
                case vertex_semantic::weights: from = &data.weights[i]; break;
                case vertex_semantic::tangent: from = &data.tangents[i]; break;
                case vertex_semantic::color: continue;
            }
            std::memcpy(vertices.data() + i * stride + a.offset, from, size_of(a.type));
        }
    }
    auto vb = backend_.create_buffer({.name = data.name + ".vertices", .kind = buffer_kind::vertex,
                                      .usage = buffer_usage::static_write_only, .initial_data = vertices});
    if (!vb) return vb.err();
    auto ib = backend_.create_buffer({.name = data.name + ".indices", .kind = buffer_kind::index,
                                      .usage = buffer_usage::static_write_only,
                                      .initial_data = std::as_bytes(std::span(data.indices))});
    if (!ib) {
        (void)backend_.destroy(*vb);
        return ib.err();
    }

    mesh_desc desc{.name = data.name, .format = format, .index_buffer = *ib, .index_type = index_type::u32};
    desc.vertex_buffers[0] = *vb;
    std::vector<glm::vec3> points;
    for (std::size_t i = 0; i < data.submeshes.size(); ++i) {
        const submesh_data& sd = data.submeshes[i];
        points.clear();
        for (std::uint32_t k = 0; k < sd.index_count; ++k) points.push_back(data.positions[data.indices[sd.first_index + k]]);
        points.insert(points.end(), data.pose_points.begin(), data.pose_points.end());
        desc.submeshes.push_back({sd.first_index, sd.index_count, 0, mats.size() == 1 ? mats[0] : mats[i],
                                  compute_bounding_sphere(points)});
    }
    auto h = add_mesh(std::move(desc));
    if (!h) {
        (void)backend_.destroy(*vb);
        (void)backend_.destroy(*ib);
        return h;
    }
    points = data.positions;
    points.insert(points.end(), data.pose_points.begin(), data.pose_points.end());
    meshes_.get(*h)->bounds = compute_bounding_sphere(points);
    owned_.push_back(h->index);
    return h;
}

result<mesh_handle> scene_database::add_mesh(mesh_desc desc) {
    if (desc.submeshes.empty()) return make_error(log_code::invalid_argument, "mesh '" + desc.name + "': no submeshes");
    if (!desc.index_buffer.valid() || !desc.vertex_buffers[0].valid())
        return make_error(log_code::invalid_handle, "mesh '" + desc.name + "': vertex or index buffer missing");
    for (const submesh& s : desc.submeshes)
        if (materials_.state(s.material) != handle_state::live)
            return make_error(materials_.state(s.material) == handle_state::stale ? log_code::stale_handle
                                                                                  : log_code::invalid_handle,
                              "mesh '" + desc.name + "': a submesh's material handle is not live");
    for (const submesh& s : desc.submeshes)
        if (status fits = check_fits(desc.format, desc.name, s.material); !fits) return fits.err();
    mesh m{std::move(desc.name), std::move(desc.format), desc.vertex_buffers, desc.vertex_offsets,
           desc.index_buffer,   desc.index_offset,      desc.index_type,     std::move(desc.submeshes), {}};
    // The mesh sphere encloses its submeshes' spheres.
    bounding_sphere b = m.submeshes[0].bounds;
    for (const submesh& s : m.submeshes) {
        const float d = glm::length(s.bounds.center - b.center);
        if (d + s.bounds.radius > b.radius) {
            const float r = (b.radius + d + s.bounds.radius) * 0.5f;
            if (d > 0) b.center += (s.bounds.center - b.center) * ((r - b.radius) / d);
            b.radius = r;
        }
    }
    m.bounds = b;
    return meshes_.insert(std::move(m));
}

status scene_database::check_fits(const vertex_format& format, const std::string& mesh_name, material_handle mh) const {
    const material* mat = materials_.get(mh);
    if (!mat) return make_error(log_code::invalid_handle, "mesh '" + mesh_name + "': a material handle is not live");
    for (std::size_t p = 0; p < mat->passes.size(); ++p) {
        auto read = backend_.pipeline_vertex_format(mat->passes[p].pipeline);
        if (!read) return make_error(read.err().code, "mesh '" + mesh_name + "', material '" + mat->name + "': " + read.err().message);
        const std::string who = "mesh '" + mesh_name + "': material '" + mat->name + "' (pass " + std::to_string(p) +
                                ") draws it with a pipeline that reads ";
        for (const vertex_attribute& a : read->attributes)  // what is missing first: the likelier mistake
            if (!format.find(a.semantic))
                return make_error(log_code::invalid_argument, who + std::string(to_string(a.semantic)) + ", which the mesh does not have");
        for (const vertex_attribute& a : read->attributes) {
            const vertex_attribute* has = format.find(a.semantic);
            if (!(*has == a) || format.strides[a.stream] != read->strides[a.stream])
                return make_error(log_code::invalid_argument,
                                  who + std::string(to_string(a.semantic)) + " laid out otherwise than the mesh has it (offset " +
                                      std::to_string(a.offset) + ", stride " + std::to_string(read->strides[a.stream]) +
                                      "; the mesh: offset " + std::to_string(has->offset) + ", stride " +
                                      std::to_string(format.strides[has->stream]) + ")");
        }
    }
    return {};
}

status scene_database::remove(mesh_handle h) {
    const mesh* m = meshes_.get(h);
    if (!m) return make_error(meshes_.state(h) == handle_state::stale ? log_code::stale_handle : log_code::invalid_handle,
                              "remove: mesh handle is not live");
    auto owned = std::find(owned_.begin(), owned_.end(), h.index);
    if (owned != owned_.end()) {
        (void)backend_.destroy(m->vertex_buffers[0]);
        (void)backend_.destroy(m->index_buffer);
        owned_.erase(owned);
    }
    meshes_.erase(h);
    return {};
}

status scene_database::remove(material_handle h) {
    if (!materials_.erase(h))
        return make_error(materials_.state(h) == handle_state::stale ? log_code::stale_handle : log_code::invalid_handle,
                          "remove: material handle is not live");
    return {};
}

}  // namespace pace
