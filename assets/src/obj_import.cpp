#include "pace/assets/obj_import.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>

#include <tiny_obj_loader.h>

#include "pace/base/budget.hpp"
#include "pace/base/file_io.hpp"
#include "pace/base/text_lines.hpp"

#include "polygon_triangulate.hpp"

namespace pace {

namespace {

// Splits a line at spaces and tabs.
std::vector<std::string_view> words(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
    return out;
}

// A UTF-8 byte order mark, which some editors write first, is no part of the first line.
std::string_view without_bom(std::string_view text) { return text.rfind("\xEF\xBB\xBF", 0) == 0 ? text.substr(3) : text; }

bool finite_number(std::string_view w) {
    const std::string s(w);
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size() && std::isfinite(v) && std::fabs(v) <= 3.0e38;
}

// tinyobjloader trusts its input: it reads past a line's end for a vertex with too few numbers,
// mis-splits lines at control characters, and does not check that face indices refer to
// existing vertices. This pass checks each line first, so a malformed file is an error that
// names its line, and the library only ever sees lines it parses correctly.
// What the line check counted: what tinyobjloader and the conversion will hold is known from it.
struct obj_counts {
    std::uint64_t values[3] = {0, 0, 0};  // v, vt, vn
    std::uint64_t corners = 0;            // face corners
    std::uint64_t faces = 0;
    // Bytes held at the parse's peak: the text twice (it and the stream tinyobjloader reads), each
    // v (position and colour), vt and vn as floats, each corner three times (tinyobjloader's,
    // the material's list, the output index) with, at worst, a vertex of its own (its key in the
    // map of unique vertices and its attributes), and each face's count, material and group.
    std::uint64_t bytes(std::uint64_t text) const {
        const std::uint64_t per_corner = 12 + 12 + 4 + 80 + 32;
        return saturating_add(saturating_add(saturating_mul(text, 2), saturating_mul(values[0], 24) + saturating_mul(values[1], 8) +
                                                                          saturating_mul(values[2], 12)),
                              saturating_add(saturating_mul(corners, per_corner), saturating_mul(faces, 9)));
    }
};

std::string check_lines(std::string_view text, std::string_view name, obj_counts& counted) {
    long counts[3] = {0, 0, 0};  // v, vt, vn
    struct face_ref {
        std::size_t line;
        long idx[3];
        long seen[3];
    };
    std::vector<face_ref> refs;
    std::size_t line_no = 0;
    auto at = [&](std::size_t line) { return std::string(name) + ":" + std::to_string(line) + ": "; };
    while (!text.empty()) {
        const std::string_view line = next_line(text);
        ++line_no;
        if (const int c = control_character(line); c >= 0) {
            char hex[16];  // room for any int: GCC without optimisation cannot bound c
            std::snprintf(hex, sizeof hex, "0x%02x", c);
            return at(line_no) + "control character " + hex + " in the line; an OBJ holds text lines only";
        }
        const std::vector<std::string_view> w = words(line);
        if (w.empty() || w[0].front() == '#') continue;
        const std::string_view tag = w[0];
        const std::size_t n = w.size() - 1;
        auto numbers = [&](std::size_t lo, std::size_t hi, const char* what) -> std::string {
            if (n < lo || n > hi)
                return at(line_no) + "'" + std::string(tag) + "' needs " +
                       (lo == hi ? std::to_string(lo) : std::to_string(lo) + " to " + std::to_string(hi)) + " numbers (" + what +
                       "), got " + std::to_string(n);
            for (std::size_t i = 1; i <= n; ++i)
                if (!finite_number(w[i]))
                    return at(line_no) + "'" + std::string(tag) + "': '" + std::string(w[i]) + "' is not a finite number";
            return {};
        };
        std::string problem;
        if (tag == "v") {
            // x y z, with an optional w, or with an r g b colour
            problem = numbers(3, 7, "x y z [w] or x y z r g b");
            ++counts[0];
        } else if (tag == "vt") {
            problem = numbers(1, 3, "u [v [w]]");
            ++counts[1];
        } else if (tag == "vn") {
            problem = numbers(3, 3, "x y z");
            ++counts[2];
        } else if (tag == "f" || tag == "l" || tag == "p") {
            if (n == 0) return at(line_no) + "'" + std::string(tag) + "' names no vertex";
            // tinyobjloader keeps a face's corner count in a byte.
            if (tag == "f" && n > max_face_corners)
                return at(line_no) + "a face of " + std::to_string(n) + " corners (at most " + std::to_string(max_face_corners) + ")";
            counted.corners += n;
            ++counted.faces;
            for (std::size_t k = 1; k <= n; ++k) {
                const std::string_view vert = w[k];
                face_ref r{line_no, {0, 0, 0}, {counts[0], counts[1], counts[2]}};
                std::size_t part = 0, start = 0;
                for (std::size_t i = 0; i <= vert.size(); ++i) {
                    if (i < vert.size() && vert[i] != '/') continue;
                    if (part >= 3) return at(line_no) + "vertex '" + std::string(vert) + "' has more than three parts";
                    const std::string_view num = vert.substr(start, i - start);
                    if (num.empty()) {
                        if (part == 0) return at(line_no) + "vertex '" + std::string(vert) + "' has no position index";
                    } else {
                        long v = 0;
                        auto [p, ec] = std::from_chars(num.data(), num.data() + num.size(), v);
                        if (ec != std::errc() || p != num.data() + num.size() || v == 0)
                            return at(line_no) + "vertex '" + std::string(vert) + "': '" + std::string(num) +
                                   "' is not an index (a non-zero whole number)";
                        r.idx[part] = v;
                    }
                    ++part;
                    start = i + 1;
                }
                refs.push_back(r);
            }
        }
        if (!problem.empty()) return problem;
    }
    for (int k = 0; k < 3; ++k) counted.values[k] = std::uint64_t(counts[k]);
    static const char* what[3] = {"vertex", "texture coordinate", "normal"};
    for (const face_ref& r : refs) {
        for (int k = 0; k < 3; ++k) {
            const long i = r.idx[k];
            // Negative indices count back from the vertices defined so far.
            const bool bad = i > counts[k] || (i < 0 && -i > r.seen[k]);
            if (bad && i > 0)
                return at(r.line) + "face refers to " + what[k] + " " + std::to_string(i) + " but the file defines " +
                       std::to_string(counts[k]);
            if (bad)
                return at(r.line) + "face refers to " + what[k] + " " + std::to_string(i) + " but only " +
                       std::to_string(r.seen[k]) + " are defined before it";
        }
    }
    return {};
}

// Reads the MTL files an OBJ names: from memory (one text for every mtllib), or from files
// beside the OBJ, within bounds. A path out of the OBJ's folder fails the import.
class mtl_reader final : public tinyobj::MaterialReader {
public:
    mtl_reader(const std::filesystem::path* obj, std::string_view text) : obj_(obj), text_(text) {}

    bool operator()(const std::string& id, std::vector<tinyobj::material_t>* materials, std::map<std::string, int>* map,
                    std::string* warn, std::string* err) override {
        std::string text;
        if (!obj_) {
            text = std::string(text_);
        } else {
            auto path = resolve_beside(*obj_, id, "mtllib");
            if (!path) return failed(path.err());
            auto bytes = read_file(*path, max_mtl_bytes, "MTL file");
            if (!bytes) return failed(bytes.err());
            if (std::string problem = check_mtl(*bytes, path->string()); !problem.empty())
                return failed(make_error(log_code::parse_error, problem));
            text = std::string(without_bom(*bytes));
        }
        std::istringstream in(text);
        tinyobj::LoadMtl(map, materials, &in, warn, err);
        return true;
    }

    const std::optional<error>& problem() const { return problem_; }

    // The MTL's own lines: text only, and at most max_obj_materials materials, counted before
    // tinyobjloader makes (and copies) one for each.
    static std::string check_mtl(std::string_view text, std::string_view name) {
        std::size_t materials = 0;
        for (std::size_t line = 1; !text.empty(); ++line) {
            const std::string_view l = next_line(text);
            if (control_character(l) >= 0)
                return std::string(name) + ":" + std::to_string(line) + ": control character in the line; an MTL holds text lines only";
            const std::vector<std::string_view> w = words(l);
            if (!w.empty() && w[0] == "newmtl" && ++materials > max_obj_materials)
                return std::string(name) + ":" + std::to_string(line) + ": more than " + std::to_string(max_obj_materials) + " materials";
        }
        return {};
    }

private:
    bool failed(error e) {
        if (!problem_) problem_ = std::move(e);
        return false;
    }
    const std::filesystem::path* obj_;
    std::string_view text_;
    std::optional<error> problem_;
};

// `file`: the OBJ's path when read from a file; texture paths in its MTL are relative to it.
result<mesh_data> convert(const tinyobj::attrib_t& attrib, const std::vector<tinyobj::shape_t>& shapes,
                          const std::vector<tinyobj::material_t>& materials, std::string_view name,
                          const std::filesystem::path* file) {
    mesh_data out;
    out.name = std::string(name);
    for (const tinyobj::material_t& m : materials) {
        material_data md;
        md.name = m.name;
        md.diffuse = {m.diffuse[0], m.diffuse[1], m.diffuse[2], m.dissolve};
        md.diffuse_texture = m.diffuse_texname;
        if (file && !md.diffuse_texture.empty()) {
            auto path = resolve_beside(*file, md.diffuse_texture, "map_Kd");
            if (!path) return path.err();
            md.diffuse_texture = path->string();
        }
        out.materials.push_back(md);
    }
    const bool has_default = out.materials.empty();
    if (has_default) out.materials.push_back({"default", {0.8f, 0.8f, 0.8f, 1.0f}, {}});

    // Group triangles by material; one submesh each, in material order.
    std::map<int, std::vector<tinyobj::index_t>> by_material;
    std::vector<glm::vec3> corners;
    std::vector<std::uint32_t> triangles;
    std::uint64_t steps_left = max_triangulation_steps;
    int default_material = -1;  // added for faces without a material while others have one
    for (const tinyobj::shape_t& shape : shapes) {
        const auto& ids = shape.mesh.material_ids;
        std::size_t first = 0;  // the face's first index
        for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); first += shape.mesh.num_face_vertices[f], ++f) {
            const std::size_t n = shape.mesh.num_face_vertices[f];
            if (n < 3 || first + n > shape.mesh.indices.size()) continue;
            // Polygons are triangulated here, in time bounded by their corners (polygon_triangulate.hpp).
            corners.clear();
            for (std::size_t k = 0; k < n; ++k) {
                const int vi = shape.mesh.indices[first + k].vertex_index;
                if (vi < 0 || std::size_t(vi) * 3 + 2 >= attrib.vertices.size())
                    return make_error(log_code::parse_error, std::string(name) + ": a face refers to a vertex the file does not define");
                corners.emplace_back(attrib.vertices[3 * std::size_t(vi)], attrib.vertices[3 * std::size_t(vi) + 1],
                                     attrib.vertices[3 * std::size_t(vi) + 2]);
            }
            triangles.clear();
            if (!triangulate_polygon(corners, triangles, steps_left))
                return make_error(log_code::input_too_large, std::string(name) + ": face " + std::to_string(f + 1) + " of '" + shape.name +
                                                                 "' (a concave polygon of " + std::to_string(n) +
                                                                 " corners) takes the file's concave polygons past " +
                                                                 std::to_string(max_triangulation_steps) + " triangulation steps");
            int mat = f < ids.size() ? ids[f] : -1;
            if (mat < 0 || mat >= int(out.materials.size())) mat = has_default ? 0 : default_material;
            if (mat < 0) {
                out.materials.push_back({"default", {0.8f, 0.8f, 0.8f, 1.0f}, {}});
                mat = default_material = int(out.materials.size()) - 1;
            }
            auto& dst = by_material[mat];
            if (by_material.size() > max_obj_materials)
                return make_error(log_code::input_too_large, std::string(name) + ": faces of more than " +
                                                                 std::to_string(max_obj_materials) + " materials");
            for (std::uint32_t k : triangles) dst.push_back(shape.mesh.indices[first + k]);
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
                // The line check counts as the OBJ format does; tinyobjloader's own arrays are
                // checked again here, so no index it returns is trusted.
                const auto in = [](int index, std::size_t values, std::size_t per) {
                    return index >= 0 && (std::size_t(index) + 1) * per <= values;
                };
                if (!in(i.vertex_index, attrib.vertices.size(), 3) ||
                    (has_normals && i.normal_index >= 0 && !in(i.normal_index, attrib.normals.size(), 3)) ||
                    (has_uvs && i.texcoord_index >= 0 && !in(i.texcoord_index, attrib.texcoords.size(), 2)))
                    return make_error(log_code::parse_error, std::string(name) + ": a face refers to a vertex, normal or "
                                                                               "texture coordinate the file does not define");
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
    // A mesh of no extent (every vertex at one point) draws nothing.
    glm::vec3 lo = out.positions.front(), hi = lo;
    for (const glm::vec3& p : out.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    if (lo == hi) return make_error(log_code::parse_error, std::string(name) + ": the mesh has no extent: every vertex is at (" +
                                                               std::to_string(lo.x) + ", " + std::to_string(lo.y) + ", " +
                                                               std::to_string(lo.z) + ")");
    return out;
}

result<mesh_data> parse(std::string_view obj_text, std::string_view mtl_text, std::string_view name,
                        const std::filesystem::path* file) {
    obj_text = without_bom(obj_text);
    mtl_text = without_bom(mtl_text);
    if (obj_text.size() > max_obj_bytes)
        return make_error(log_code::input_too_large, std::string(name) + ": the OBJ is " + std::to_string(obj_text.size()) +
                                                         " bytes; the limit is " + std::to_string(max_obj_bytes));
    obj_counts counted;
    if (std::string problem = check_lines(obj_text, name, counted); !problem.empty())
        return make_error(log_code::parse_error, problem);
    memory_account budget{std::string(name)};
    if (status s = budget.charge(counted.bytes(obj_text.size()), "its " + std::to_string(counted.corners) + " face corners and " +
                                                                   std::to_string(counted.values[0]) + " vertices parsed");
        !s)
        return s.err();
    if (!file && !mtl_text.empty())
        if (std::string problem = mtl_reader::check_mtl(mtl_text, std::string(name) + " (MTL)"); !problem.empty())
            return make_error(log_code::parse_error, problem);
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    std::istringstream in{std::string(obj_text)};
    mtl_reader mtl(file, mtl_text);
    const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, &mtl, /*triangulate=*/false,
                                     /*default_vcols_fallback=*/false);
    if (mtl.problem()) return *mtl.problem();
    if (!ok) {
        while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
        return make_error(log_code::parse_error, std::string(name) + ": " + (err.empty() ? "malformed OBJ" : err));
    }
    if (!warn.empty()) {
        while (!warn.empty() && warn.back() == '\n') warn.pop_back();
        log(log_level::warning, log_code::parse_error, std::string(name) + ": " + warn);
    }
    return convert(attrib, shapes, materials, name, file);
}

}  // namespace

result<mesh_data> import_obj(const std::filesystem::path& path) {
    auto text = read_file(path, max_obj_bytes, "OBJ");
    if (!text) return text.err();
    return parse(*text, {}, path.string(), &path);
}

result<mesh_data> import_obj_text(std::string_view obj_text, std::string_view mtl_text, std::string_view name) {
    return parse(obj_text, mtl_text, name, nullptr);
}

}  // namespace pace
