#include "pace/obj_import.hpp"

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>

#include <tiny_obj_loader.h>

namespace pace {

namespace {

// tinyobjloader does not check that face indices refer to existing vertices, and names no
// line when it does not. This pass finds the first face that points outside the file's
// arrays, so the message can name its line.
std::string check_face_indices(std::string_view text, std::string_view name) {
    long counts[3] = {0, 0, 0};  // v, vt, vn
    struct face_ref {
        std::size_t line;
        long idx[3];
        long seen[3];
    };
    std::vector<face_ref> refs;
    std::size_t line_no = 0;
    std::istringstream in{std::string(text)};
    std::string line;
    while (std::getline(in, line)) {
        ++line_no;
        std::istringstream ls(line);
        std::string tag;
        ls >> tag;
        if (tag == "v") ++counts[0];
        else if (tag == "vt") ++counts[1];
        else if (tag == "vn") ++counts[2];
        else if (tag == "f") {
            std::string vert;
            while (ls >> vert) {
                face_ref r{line_no, {0, 0, 0}, {counts[0], counts[1], counts[2]}};
                std::size_t part = 0, start = 0;
                for (std::size_t i = 0; i <= vert.size() && part < 3; ++i) {
                    if (i == vert.size() || vert[i] == '/') {
                        if (i > start) r.idx[part] = std::strtol(vert.c_str() + start, nullptr, 10);
                        ++part;
                        start = i + 1;
                    }
                }
                refs.push_back(r);
            }
        }
    }
    static const char* what[3] = {"vertex", "texture coordinate", "normal"};
    for (const face_ref& r : refs) {
        for (int k = 0; k < 3; ++k) {
            const long i = r.idx[k];
            // Negative indices count back from the vertices defined so far.
            const bool bad = i > counts[k] || (i < 0 && -i > r.seen[k]);
            if (bad && i > 0)
                return std::string(name) + ":" + std::to_string(r.line) + ": face refers to " + what[k] + " " +
                       std::to_string(i) + " but the file defines " + std::to_string(counts[k]);
            if (bad)
                return std::string(name) + ":" + std::to_string(r.line) + ": face refers to " + what[k] + " " +
                       std::to_string(i) + " but only " + std::to_string(r.seen[k]) + " are defined before it";
        }
    }
    return {};
}

// `file`: the OBJ's path when read from a file; texture paths in its MTL are relative to it.
result<mesh_data> convert(const tinyobj::ObjReader& reader, std::string_view name, const std::filesystem::path* file) {
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    mesh_data out;
    out.name = std::string(name);
    for (const tinyobj::material_t& m : reader.GetMaterials()) {
        material_data md;
        md.name = m.name;
        md.diffuse = {m.diffuse[0], m.diffuse[1], m.diffuse[2], m.dissolve};
        md.diffuse_texture = m.diffuse_texname;
        if (file && !md.diffuse_texture.empty() && std::filesystem::path(md.diffuse_texture).is_relative())
            md.diffuse_texture = (file->parent_path() / md.diffuse_texture).lexically_normal().string();
        out.materials.push_back(md);
    }
    const bool has_default = out.materials.empty();
    if (has_default) out.materials.push_back({"default", {0.8f, 0.8f, 0.8f, 1.0f}, {}});

    // Group triangles by material; one submesh each, in material order.
    std::map<int, std::vector<tinyobj::index_t>> by_material;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        const auto& ids = shape.mesh.material_ids;
        for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
            if (shape.mesh.num_face_vertices[f] != 3) continue;  // lines or points; triangulated otherwise
            int mat = f < ids.size() ? ids[f] : -1;
            if (mat < 0 || mat >= int(out.materials.size())) mat = has_default ? 0 : -1;
            if (mat < 0) {  // faces without a material while others have one: add a default
                out.materials.push_back({"default", {0.8f, 0.8f, 0.8f, 1.0f}, {}});
                mat = int(out.materials.size()) - 1;
            }
            auto& dst = by_material[mat];
            for (int k = 0; k < 3; ++k) dst.push_back(shape.mesh.indices[f * 3 + k]);
        }
    }
    if (by_material.empty()) return make_error(log_code::parse_error, std::string(name) + ": no triangles");

    const bool has_normals = !attrib.normals.empty();
    const bool has_uvs = !attrib.texcoords.empty();
    std::map<std::tuple<int, int, int>, std::uint32_t> unique;
    for (const auto& [mat, idx] : by_material) {
        submesh_data sm{static_cast<std::uint32_t>(out.indices.size()), static_cast<std::uint32_t>(idx.size()),
                        static_cast<std::uint32_t>(mat)};
        for (const tinyobj::index_t& i : idx) {
            const auto key = std::make_tuple(i.vertex_index, has_normals ? i.normal_index : -1,
                                             has_uvs ? i.texcoord_index : -1);
            auto [it, inserted] = unique.try_emplace(key, static_cast<std::uint32_t>(out.positions.size()));
            if (inserted) {
                const float* v = &attrib.vertices[3 * std::size_t(i.vertex_index)];
                out.positions.emplace_back(v[0], v[1], v[2]);
                if (has_normals) {
                    const float* n = i.normal_index >= 0 ? &attrib.normals[3 * std::size_t(i.normal_index)] : nullptr;
                    out.normals.push_back(n ? glm::vec3(n[0], n[1], n[2]) : glm::vec3(0.0f));
                }
                if (has_uvs) {
                    const float* t = i.texcoord_index >= 0 ? &attrib.texcoords[2 * std::size_t(i.texcoord_index)] : nullptr;
                    out.uvs.push_back(t ? glm::vec2(t[0], t[1]) : glm::vec2(0.0f));
                }
            }
            out.indices.push_back(it->second);
        }
        out.submeshes.push_back(sm);
    }
    return out;
}

result<mesh_data> parse(std::string_view obj_text, std::string_view mtl_text, std::string_view name,
                        const std::filesystem::path* file) {
    if (std::string problem = check_face_indices(obj_text, name); !problem.empty())
        return make_error(log_code::parse_error, problem);
    tinyobj::ObjReader reader;
    tinyobj::ObjReaderConfig config;
    config.vertex_color = false;
    bool ok;
    if (file) {
        config.mtl_search_path = file->parent_path().string();
        ok = reader.ParseFromFile(file->string(), config);
    } else {
        ok = reader.ParseFromString(std::string(obj_text), std::string(mtl_text), config);
    }
    if (!ok) {
        std::string why = reader.Error();
        while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
        return make_error(log_code::parse_error, std::string(name) + ": " + (why.empty() ? "malformed OBJ" : why));
    }
    if (!reader.Warning().empty()) {
        std::string w = reader.Warning();
        while (!w.empty() && w.back() == '\n') w.pop_back();
        log(log_level::warning, log_code::parse_error, std::string(name) + ": " + w);
    }
    return convert(reader, name, file);
}

}  // namespace

result<mesh_data> import_obj(const std::filesystem::path& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) return make_error(log_code::file_not_found, path.string() + ": cannot open file");
    std::stringstream ss;
    ss << f.rdbuf();
    const std::string text = ss.str();
    return parse(text, {}, path.string(), &path);
}

result<mesh_data> import_obj_text(std::string_view obj_text, std::string_view mtl_text, std::string_view name) {
    return parse(obj_text, mtl_text, name, nullptr);
}

}  // namespace pace
