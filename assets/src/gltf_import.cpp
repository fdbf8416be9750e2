#include "pace/assets/gltf_import.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <optional>
#include <set>

#include <tiny_gltf.h>

#include "pace/base/budget.hpp"
#include "pace/base/file_io.hpp"
#include "pace/base/hash.hpp"
#include "pace/base/image.hpp"
#include "pace/base/log.hpp"
#include "pace/assets/mesh_normals.hpp"
#include "pace/assets/mesh_tangents.hpp"

#include "gltf_meshopt.hpp"
#include "gltf_prescan.hpp"

namespace pace {

namespace {

// Names in messages are the file's own text: control characters (a %00 a URI decodes to) are
// written as \xNN so a message is never cut short or rewritten by them.
std::string printable(std::string_view text) {
    std::string out;
    for (char c : text) {
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02x", unsigned(static_cast<unsigned char>(c)));
            out += hex;
        } else {
            out += c;
        }
    }
    return out;
}

// Where tinygltf reads external files (buffers, images): only inside the file's own folder,
// within the size limits, and nowhere for a file given as bytes.
struct file_access {
    std::filesystem::path owner;
    std::string problem;
};

// tinygltf joins an empty base folder and the URI as "./URI".
std::string relative(const std::string& path) { return path.rfind("./", 0) == 0 ? path.substr(2) : path; }

bool file_exists(const std::string& path, void* user) {
    const std::string uri = relative(path);
    auto* a = static_cast<file_access*>(user);
    if (a->owner.empty()) {
        a->problem = "external file '" + uri + "' of a glTF given as bytes (nothing beside it may be read)";
        return false;
    }
    auto p = resolve_beside(a->owner, uri, "glTF");
    if (!p) a->problem = p.err().message;
    else if (!std::filesystem::is_regular_file(*p)) a->problem = "external file '" + uri + "' is not there beside it";
    return p && std::filesystem::is_regular_file(*p);
}
std::string expand_path(const std::string& path, void*) { return path; }  // no ~, no variables
bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    const std::string uri = relative(path);
    auto* a = static_cast<file_access*>(user);
    if (a->owner.empty()) {
        *err = a->problem = "external file '" + uri + "' of a glTF given as bytes (nothing beside it may be read)";
        return false;
    }
    auto p = resolve_beside(a->owner, uri, "glTF");
    if (!p) {
        *err = a->problem = p.err().message;
        return false;
    }
    auto text = read_file(*p, max_gltf_bytes, "glTF buffer or image");
    if (!text) {
        *err = a->problem = text.err().message;
        return false;
    }
    out->assign(text->begin(), text->end());
    return true;
}
bool write_whole_file(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    *err = "the importer writes no files";
    return false;
}

// Images are decoded by Pace's own bounded reader (rows bottom first, as Pace keeps images),
// once each: images whose bytes are the same share one decoded copy, and each new one is charged
// to the import's budget from its header before it is decoded. tinygltf's own copy is left
// empty; the importer takes the pixels from `decoded`.
struct image_loader {
    std::string file;
    memory_account& budget;
    std::string problem;
    std::vector<std::shared_ptr<const image_rgba8>> decoded;  // by image index
    std::vector<std::string> problems;                        // by image index: why it was not decoded
    std::vector<std::pair<std::uint64_t, std::shared_ptr<const image_rgba8>>> seen;  // hash and size of the bytes
    std::vector<int> in_views;  // images whose bytes are a buffer view's, decoded after loading
};
// Decodes image `index` from `data` (or finds the copy already decoded from the same bytes).
bool take_image(image_loader* l, tinygltf::Image* image, int index, std::span<const std::byte> data, std::string* err) {
    const std::string name = l->file + ": image " + std::to_string(index);
    if (std::size_t(index) >= l->decoded.size()) l->decoded.resize(std::size_t(index) + 1), l->problems.resize(std::size_t(index) + 1);
    auto refuse = [&](std::string why) {
        *err = l->problem = l->problems[std::size_t(index)] = std::move(why);
        return false;
    };
    const std::uint64_t hash = fnv1a_value(std::uint64_t(data.size()), fnv1a(data));
    std::shared_ptr<const image_rgba8> shared;
    for (const auto& [h, img] : l->seen)
        if (h == hash) shared = img;
    if (!shared) {
        const image_read_options options{.any_format = true, .max_side = 8192, .max_pixels = 1ull << 24};
        auto header = image_header(data, name, options);
        if (!header) return refuse(header.err().message);
        if (status s = l->budget.charge(saturating_mul(saturating_mul(header->width, header->height), 4),
                                        "image " + std::to_string(index) + " (" + std::to_string(header->width) + "x" +
                                            std::to_string(header->height) + " RGBA8, decoded)");
            !s)
            return refuse(s.err().message);
        auto decoded = decode_image(data, name, options);
        if (!decoded) return refuse(decoded.err().message);
        shared = std::make_shared<const image_rgba8>(std::move(*decoded));
        l->seen.emplace_back(hash, shared);
    }
    image->width = int(shared->width);
    image->height = int(shared->height);
    image->component = 4;
    image->bits = 8;
    image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    l->decoded[std::size_t(index)] = std::move(shared);
    return true;
}
bool load_image(tinygltf::Image* image, int index, std::string* err, std::string*, int, int, const unsigned char* bytes,
                int size, void* user) {
    auto* l = static_cast<image_loader*>(user);
    if (image->bufferView >= 0) {
        // tinygltf 2.7 hands over a view's bytes without checking them against its buffer (and
        // a compressed view is not decoded yet): the image is decoded after loading, checked.
        l->in_views.push_back(index);
        return true;
    }
    return take_image(l, image, index, std::as_bytes(std::span(bytes, std::size_t(size))), err);
}
// The images in buffer views, each view checked against its buffer first.
void take_view_images(image_loader& l, tinygltf::Model& model) {
    for (int index : l.in_views) {
        if (std::size_t(index) >= model.images.size()) continue;
        tinygltf::Image& image = model.images[std::size_t(index)];
        if (std::size_t(index) >= l.decoded.size()) l.decoded.resize(std::size_t(index) + 1), l.problems.resize(std::size_t(index) + 1);
        const tinygltf::BufferView& v = model.bufferViews[std::size_t(image.bufferView)];  // tinygltf checked both indices
        const tinygltf::Buffer& b = model.buffers[std::size_t(v.buffer)];
        if (v.byteOffset > b.data.size() || v.byteLength > b.data.size() - v.byteOffset) {
            l.problems[std::size_t(index)] = "its buffer view " + std::to_string(image.bufferView) + " (bytes " + std::to_string(v.byteOffset) +
                                             " + " + std::to_string(v.byteLength) + ") runs past its buffer's " +
                                             std::to_string(b.data.size()) + " bytes";
            continue;
        }
        std::string err;
        (void)take_image(&l, &image, index, std::as_bytes(std::span(b.data.data() + v.byteOffset, v.byteLength)), &err);
    }
}

class importer {
public:
    importer(const tinygltf::Model& m, std::string file, const gltf_limits& limits, memory_account& budget, const image_loader& images)
        : m_(m), file_(std::move(file)), limits_(limits), budget_(budget), images_(images) {}
    result<animated_model> run();

private:
    error fail(const std::string& what) const { return {log_code::parse_error, file_ + ": " + printable(what)}; }

    // An accessor's elements as `components` numbers each (floats: normalized integers scaled to
    // [0, 1] or [-1, 1]), checked against its buffer view and buffer. `types` are the component
    // types allowed; `what` names the accessor's use in errors.
    result<std::vector<double>> read(int index, int type, std::initializer_list<int> types, const std::string& what) const;
    // The same checks, each element's components handed to `each(i, const double*)` (which
    // returns a status) instead of kept: no temporary the size of the accessor.
    template <class F>
    status visit(int index, int type, std::initializer_list<int> types, const std::string& what, F&& each) const;

    status check_hierarchy();
    // KHR_texture_transform of a texture as the 3x3 matrix the spec gives (translation *
    // rotation * scale, of (u, v, 1)); the identity without one. `where` names the texture.
    result<glm::mat3> texture_transform(const tinygltf::ExtensionMap& extensions, const std::string& where) const;
    // The transform a material's texture coordinates take: its first texture's (base colour,
    // metallic-roughness, normal, occlusion, emissive), the identity without textures.
    result<glm::mat3> uv_transform(int material) const;
    // A material's texture: its decoded image (null when the slot is empty); a texture whose
    // transform differs from the one the coordinates took, or that names another TEXCOORD, is a warning.
    template <class Info>
    result<std::shared_ptr<const image_rgba8>> texture_image(int material, const char* slot, const Info& info, const glm::mat3& uv) const;
    // glTF material `index` as material_data: factors, textures, alpha and sides.
    status read_material(int index, material_data& md) const;
    // A primitive's morph targets (its vertices from `base`, `count` of them): their deltas placed
    // as the vertices are, the node's rest weights applied to the vertices, and the deltas kept
    // as the model's targets where the node's weights are animated (rig_.morph_base).
    status read_targets(const tinygltf::Node& node, int n, const tinygltf::Primitive& prim, const std::string& where, std::size_t base,
                        std::size_t count, const glm::mat4& place, const glm::mat3& normal_place, mesh_data& mesh, skeleton& s);
    status build_mesh(animated_model& out);
    // The skeleton of a rigged model (a skin, or animation over a mesh node): every skin's joints
    // and a rigid joint per unskinned mesh node; nothing for a static file.
    status build_rig(animated_model& out);
    status build_clips(animated_model& out);
    glm::mat4 rest_local(int node) const;
    result<node_transform> rest_of(int node) const;

    const tinygltf::Model& m_;
    std::string file_;
    gltf_limits limits_;
    memory_account& budget_;
    const image_loader& images_;
    std::vector<int> parent_;
    std::vector<int> order_;  // the scene's nodes, parents first
    std::vector<glm::mat4> global_;
    std::vector<int> skeleton_index_;  // glTF node -> skeleton node, or -1
    struct {
        std::vector<int> skin_base;  // per skin: its first joint, or -1 when no mesh uses it
        std::vector<glm::mat4> skin_place;  // per skin: the dequantization its vertices take (B above)
        std::vector<int> rigid_joint;  // per node: the joint of an unskinned mesh node, or -1
        std::set<int> weights_animated;  // nodes whose morph weights a clip animates
        std::vector<int> morph_base;  // per node: its first morph target in the model, or -1 (none kept)
    } rig_;
};

int components_of(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return 1;
        case TINYGLTF_TYPE_VEC2: return 2;
        case TINYGLTF_TYPE_VEC3: return 3;
        case TINYGLTF_TYPE_VEC4: return 4;
        case TINYGLTF_TYPE_MAT4: return 16;
    }
    return 0;
}
const char* type_name(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return "SCALAR";
        case TINYGLTF_TYPE_VEC2: return "VEC2";
        case TINYGLTF_TYPE_VEC3: return "VEC3";
        case TINYGLTF_TYPE_VEC4: return "VEC4";
        case TINYGLTF_TYPE_MAT4: return "MAT4";
    }
    return "another type";
}
std::size_t component_size(int t) {
    switch (t) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    }
    return 0;
}

template <class F>
status importer::visit(int index, int type, std::initializer_list<int> types, const std::string& what, F&& each) const {
    const std::string name = "accessor " + std::to_string(index) + " (" + what + ")";
    if (index < 0 || std::size_t(index) >= m_.accessors.size()) return fail(name + ": no such accessor");
    const tinygltf::Accessor& a = m_.accessors[std::size_t(index)];
    if (a.sparse.isSparse) return fail(name + ": sparse accessors are not read");
    if (a.type != type) return fail(name + ": " + type_name(a.type) + ", expected " + type_name(type));
    if (std::find(types.begin(), types.end(), a.componentType) == types.end())
        return fail(name + ": component type " + std::to_string(a.componentType) + " is not one this attribute may have");
    if (a.count == 0) return fail(name + ": no elements");
    if (a.count > limits_.max_indices) return fail(name + ": " + std::to_string(a.count) + " elements (at most " +
                                                   std::to_string(limits_.max_indices) + ")");
    if (a.bufferView < 0 || std::size_t(a.bufferView) >= m_.bufferViews.size())
        return fail(name + ": buffer view " + std::to_string(a.bufferView) + " does not exist");
    const tinygltf::BufferView& v = m_.bufferViews[std::size_t(a.bufferView)];
    if (v.buffer < 0 || std::size_t(v.buffer) >= m_.buffers.size())
        return fail(name + ": buffer view " + std::to_string(a.bufferView) + "'s buffer " + std::to_string(v.buffer) + " does not exist");
    const tinygltf::Buffer& b = m_.buffers[std::size_t(v.buffer)];
    if (v.byteOffset > b.data.size() || v.byteLength > b.data.size() - v.byteOffset)
        return fail(name + ": buffer view " + std::to_string(a.bufferView) + " (bytes " + std::to_string(v.byteOffset) + " + " +
                    std::to_string(v.byteLength) + ") runs past its buffer's " + std::to_string(b.data.size()) + " bytes");
    const int n = components_of(type);
    const std::size_t csize = component_size(a.componentType);
    const std::size_t element = csize * std::size_t(n);
    const std::size_t stride = v.byteStride ? v.byteStride : element;
    if (stride < element) return fail(name + ": byte stride " + std::to_string(stride) + " is less than an element's " +
                                      std::to_string(element) + " bytes");
    // A stride is at most 252 bytes (tinygltf refuses more), so with at most max_indices elements
    // the span cannot wrap; the offset is compared before it is added, so one declared near 2^64
    // is refused instead of wrapping the end back inside the view.
    const std::uint64_t span = std::uint64_t(a.count - 1) * stride + element;
    if (a.byteOffset > v.byteLength || span > v.byteLength - a.byteOffset)
        return fail(name + ": its " + std::to_string(a.count) + " elements from byte " + std::to_string(a.byteOffset) +
                    " (" + std::to_string(span) + " bytes) run past buffer view " + std::to_string(a.bufferView) +
                    ", which holds " + std::to_string(v.byteLength));
    const unsigned char* base = b.data.data() + v.byteOffset + a.byteOffset;
    double x[16];
    for (std::size_t i = 0; i < a.count; ++i) {
        for (int c = 0; c < n; ++c) {
            const unsigned char* p = base + i * stride + std::size_t(c) * csize;
            double& out = x[c];
            switch (a.componentType) {
                case TINYGLTF_COMPONENT_TYPE_BYTE: { std::int8_t q; std::memcpy(&q, p, 1); out = a.normalized ? std::max(q / 127.0, -1.0) : q; break; }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: { std::uint8_t q; std::memcpy(&q, p, 1); out = a.normalized ? q / 255.0 : q; break; }
                case TINYGLTF_COMPONENT_TYPE_SHORT: { std::int16_t q; std::memcpy(&q, p, 2); out = a.normalized ? std::max(q / 32767.0, -1.0) : q; break; }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { std::uint16_t q; std::memcpy(&q, p, 2); out = a.normalized ? q / 65535.0 : q; break; }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { std::uint32_t q; std::memcpy(&q, p, 4); out = q; break; }
                case TINYGLTF_COMPONENT_TYPE_FLOAT: {
                    float q;
                    std::memcpy(&q, p, 4);
                    if (!std::isfinite(q)) return fail(name + ": element " + std::to_string(i) + " is not a finite number");
                    out = q;
                    break;
                }
                default: out = 0; break;
            }
        }
        if (status st = each(i, static_cast<const double*>(x)); !st) return st;
    }
    return {};
}

result<std::vector<double>> importer::read(int index, int type, std::initializer_list<int> types, const std::string& what) const {
    // Small arrays only (keys, inverse bind matrices): eight bytes a component, within what the
    // budget has left. Vertex attributes and indices are visited into the mesh's own arrays.
    const std::size_t n = std::size_t(components_of(type));
    if (index >= 0 && std::size_t(index) < m_.accessors.size())
        if (const std::uint64_t bytes = saturating_mul(saturating_mul(m_.accessors[std::size_t(index)].count, n), sizeof(double));
            !budget_.fits(bytes))
            return budget_.charge(bytes, "accessor " + std::to_string(index) + " (" + what + ") read").err();
    std::vector<double> out;
    if (status st = visit(index, type, types, what, [&](std::size_t, const double* x) {
            out.insert(out.end(), x, x + n);
            return status{};
        });
        !st)
        return st.err();
    return out;
}

status importer::check_hierarchy() {
    const std::size_t n = m_.nodes.size();
    if (n > limits_.max_nodes)
        return fail(std::to_string(n) + " nodes (at most " + std::to_string(limits_.max_nodes) + ")");
    parent_.assign(n, -1);
    for (std::size_t i = 0; i < n; ++i)
        for (int c : m_.nodes[i].children) {
            if (c < 0 || std::size_t(c) >= n) return fail("node " + std::to_string(i) + ": child " + std::to_string(c) + " does not exist");
            if (parent_[std::size_t(c)] >= 0 || std::size_t(c) == i)
                return fail("node " + std::to_string(c) + " has more than one parent (node " + std::to_string(i) + " too)");
            parent_[std::size_t(c)] = int(i);
        }
    // A node on a cycle has a parent; one with a parent whose chain never reaches a root is on one.
    for (std::size_t i = 0; i < n; ++i) {
        int at = int(i);
        for (std::size_t steps = 0; at >= 0; ++steps, at = parent_[std::size_t(at)])
            if (steps > n) return fail("node " + std::to_string(i) + ": the node hierarchy has a cycle");
    }
    std::vector<int> roots;
    if (!m_.scenes.empty()) {
        const int s = m_.defaultScene >= 0 ? m_.defaultScene : 0;
        if (std::size_t(s) >= m_.scenes.size()) return fail("the default scene " + std::to_string(s) + " does not exist");
        for (int r : m_.scenes[std::size_t(s)].nodes) {
            if (r < 0 || std::size_t(r) >= n) return fail("scene " + std::to_string(s) + ": node " + std::to_string(r) + " does not exist");
            if (parent_[std::size_t(r)] >= 0) return fail("scene " + std::to_string(s) + ": node " + std::to_string(r) + " is not a root");
            roots.push_back(r);
        }
    } else {
        for (std::size_t i = 0; i < n; ++i)
            if (parent_[i] < 0) roots.push_back(int(i));
    }
    global_.assign(n, glm::mat4(1.0f));
    std::vector<int> stack(roots.rbegin(), roots.rend());
    while (!stack.empty()) {
        const int at = stack.back();
        stack.pop_back();
        auto rest = rest_of(at);
        if (!rest) return rest.err();
        global_[std::size_t(at)] = parent_[std::size_t(at)] < 0 ? rest->local() : global_[std::size_t(parent_[std::size_t(at)])] * rest->local();
        order_.push_back(at);
        const auto& children = m_.nodes[std::size_t(at)].children;
        for (auto c = children.rbegin(); c != children.rend(); ++c) stack.push_back(*c);
    }
    return {};
}

result<node_transform> importer::rest_of(int index) const {
    const tinygltf::Node& node = m_.nodes[std::size_t(index)];
    const std::string name = "node " + std::to_string(index) + (node.name.empty() ? "" : " '" + node.name + "'");
    auto finite = [](const std::vector<double>& v) {
        return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x) && std::fabs(x) < 1e30; });
    };
    node_transform t;
    if (!node.matrix.empty()) {
        if (node.matrix.size() != 16 || !finite(node.matrix)) return fail(name + ": a matrix of 16 finite numbers expected");
        glm::mat4 m;
        for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = float(node.matrix[std::size_t(i)]);
        t.matrix = m;
        return t;
    }
    if (!node.translation.empty()) {
        if (node.translation.size() != 3 || !finite(node.translation)) return fail(name + ": a translation of 3 finite numbers expected");
        t.translation = {node.translation[0], node.translation[1], node.translation[2]};
    }
    if (!node.rotation.empty()) {
        if (node.rotation.size() != 4 || !finite(node.rotation)) return fail(name + ": a rotation of 4 finite numbers expected");
        const glm::quat q(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]), float(node.rotation[2]));
        if (glm::length(q) < 1e-6f) return fail(name + ": its rotation quaternion has length 0");
        t.rotation = glm::normalize(q);
    }
    if (!node.scale.empty()) {
        if (node.scale.size() != 3 || !finite(node.scale)) return fail(name + ": a scale of 3 finite numbers expected");
        t.scale = {node.scale[0], node.scale[1], node.scale[2]};
    }
    return t;
}

result<glm::mat3> importer::uv_transform(int material) const {
    if (material < 0 || std::size_t(material) >= m_.materials.size()) return glm::mat3(1.0f);
    const tinygltf::Material& gm = m_.materials[std::size_t(material)];
    const std::string mw = "material " + std::to_string(material) + " ";
    const auto& pbr = gm.pbrMetallicRoughness;
    if (pbr.baseColorTexture.index >= 0) return texture_transform(pbr.baseColorTexture.extensions, mw + "baseColorTexture");
    if (pbr.metallicRoughnessTexture.index >= 0)
        return texture_transform(pbr.metallicRoughnessTexture.extensions, mw + "metallicRoughnessTexture");
    if (gm.normalTexture.index >= 0) return texture_transform(gm.normalTexture.extensions, mw + "normalTexture");
    if (gm.occlusionTexture.index >= 0) return texture_transform(gm.occlusionTexture.extensions, mw + "occlusionTexture");
    if (gm.emissiveTexture.index >= 0) return texture_transform(gm.emissiveTexture.extensions, mw + "emissiveTexture");
    return glm::mat3(1.0f);
}

result<glm::mat3> importer::texture_transform(const tinygltf::ExtensionMap& extensions, const std::string& texture) const {
    const auto ext = extensions.find("KHR_texture_transform");
    if (ext == extensions.end()) return glm::mat3(1.0f);
    const std::string where = texture + " KHR_texture_transform";
    const tinygltf::Value& v = ext->second;
    auto numbers = [&](const char* key, std::size_t n, std::vector<double> fallback) -> result<std::vector<double>> {
        if (!v.IsObject() || !v.Has(key)) return fallback;
        const tinygltf::Value& a = v.Get(key);
        std::vector<double> out;
        if (n == 1 && (a.IsNumber() || a.IsInt())) out.push_back(a.GetNumberAsDouble());
        else if (a.IsArray() && a.ArrayLen() == n)
            for (std::size_t i = 0; i < n; ++i)
                if (a.Get(int(i)).IsNumber() || a.Get(int(i)).IsInt()) out.push_back(a.Get(int(i)).GetNumberAsDouble());
        if (out.size() != n || !std::all_of(out.begin(), out.end(), [](double x) { return std::isfinite(x) && std::fabs(x) < 1e9; }))
            return fail(where + ": " + key + " is not " + std::to_string(n) + " finite number" + (n > 1 ? "s" : ""));
        return out;
    };
    auto offset = numbers("offset", 2, {0.0, 0.0});
    if (!offset) return offset.err();
    auto rotation = numbers("rotation", 1, {0.0});
    if (!rotation) return rotation.err();
    auto scale = numbers("scale", 2, {1.0, 1.0});
    if (!scale) return scale.err();
    if (v.IsObject() && v.Has("texCoord") && v.Get("texCoord").GetNumberAsInt() != 0)
        return fail(where + ": texCoord " + std::to_string(v.Get("texCoord").GetNumberAsInt()) + " (TEXCOORD_0 only is read)");
    const std::vector<double>& o = *offset;
    const std::vector<double>& k = *scale;
    const float c = float(std::cos((*rotation)[0])), sn = float(std::sin((*rotation)[0]));
    // Column-major: translation * rotation * scale.
    glm::mat3 t(1.0f), r(1.0f), sc(1.0f);
    t[2] = glm::vec3(float(o[0]), float(o[1]), 1.0f);
    r[0] = glm::vec3(c, -sn, 0.0f), r[1] = glm::vec3(sn, c, 0.0f);
    sc[0][0] = float(k[0]), sc[1][1] = float(k[1]);
    return t * r * sc;
}

template <class Info>
result<std::shared_ptr<const image_rgba8>> importer::texture_image(int material, const char* slot, const Info& info,
                                                                    const glm::mat3& uv) const {
    if (info.index < 0) return std::shared_ptr<const image_rgba8>{};
    const std::string mw = "material " + std::to_string(material) + " " + slot;
    if (std::size_t(info.index) >= m_.textures.size()) return fail(mw + ": texture " + std::to_string(info.index) + " does not exist");
    const int s = m_.textures[std::size_t(info.index)].source;
    if (s < 0 || std::size_t(s) >= m_.images.size()) return fail(mw + ": image " + std::to_string(s) + " does not exist");
    const auto& pixels = images_.decoded[std::size_t(s)];
    if (!pixels) {
        const std::string& why = images_.problems[std::size_t(s)];
        return fail(mw + ": image " + std::to_string(s) + " was not decoded" + (why.empty() ? "" : " (" + why + ")"));
    }
    // One set of texture coordinates is kept, transformed as the material's first texture asks.
    auto own = texture_transform(info.extensions, mw);
    if (!own) return own.err();
    if (*own != uv)
        log(log_level::warning, log_code::unsupported,
            file_ + ": " + mw + ": its KHR_texture_transform differs from the material's first texture's; that one is used");
    if (info.texCoord != 0)
        log(log_level::warning, log_code::unsupported,
            file_ + ": " + mw + ": uses TEXCOORD_" + std::to_string(info.texCoord) + "; TEXCOORD_0 is read");
    return pixels;
}

status importer::read_material(int index, material_data& md) const {
    const tinygltf::Material& gm = m_.materials[std::size_t(index)];
    const std::string mw = "material " + std::to_string(index);
    auto factor = [&](double x, const char* what, double hi) -> result<float> {
        if (!std::isfinite(x)) return fail(mw + ": " + what + " is not a finite number");
        return float(std::clamp(x, 0.0, hi));
    };
    md.metallic_roughness = true;
    const auto& pbr = gm.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() == 4)
        for (int c = 0; c < 4; ++c) {
            auto f = factor(pbr.baseColorFactor[std::size_t(c)], "baseColorFactor", 1.0);
            if (!f) return f.err();
            md.diffuse[c] = *f;
        }
    auto metallic = factor(pbr.metallicFactor, "metallicFactor", 1.0);
    if (!metallic) return metallic.err();
    auto roughness = factor(pbr.roughnessFactor, "roughnessFactor", 1.0);
    if (!roughness) return roughness.err();
    md.metallic = *metallic, md.roughness = *roughness;
    auto uv = uv_transform(index);
    if (!uv) return uv.err();
    auto base = texture_image(index, "baseColorTexture", pbr.baseColorTexture, *uv);
    if (!base) return base.err();
    if (*base) {
        md.diffuse_image = *base;
        const int s = m_.textures[std::size_t(pbr.baseColorTexture.index)].source;
        md.diffuse_texture = m_.images[std::size_t(s)].uri.empty() ? "image " + std::to_string(s) : m_.images[std::size_t(s)].uri;
    }
    auto mr = texture_image(index, "metallicRoughnessTexture", pbr.metallicRoughnessTexture, *uv);
    if (!mr) return mr.err();
    md.metallic_roughness_image = *mr;
    auto normal = texture_image(index, "normalTexture", gm.normalTexture, *uv);
    if (!normal) return normal.err();
    md.normal_image = *normal;
    if (!std::isfinite(gm.normalTexture.scale)) return fail(mw + ": normalTexture scale is not a finite number");
    md.normal_scale = float(std::clamp(gm.normalTexture.scale, -100.0, 100.0));
    auto occlusion = texture_image(index, "occlusionTexture", gm.occlusionTexture, *uv);
    if (!occlusion) return occlusion.err();
    md.occlusion_image = *occlusion;
    auto strength = factor(gm.occlusionTexture.strength, "occlusionTexture strength", 1.0);
    if (!strength) return strength.err();
    md.occlusion_strength = *strength;
    auto emissive = texture_image(index, "emissiveTexture", gm.emissiveTexture, *uv);
    if (!emissive) return emissive.err();
    md.emissive_image = *emissive;
    // KHR_materials_emissive_strength scales the factor past 1 (an HDR emitter).
    double emissive_strength = 1.0;
    if (auto e = gm.extensions.find("KHR_materials_emissive_strength"); e != gm.extensions.end()) {
        const tinygltf::Value& v = e->second;
        if (v.IsObject() && v.Has("emissiveStrength")) {
            const tinygltf::Value& x = v.Get("emissiveStrength");
            if (!(x.IsNumber() || x.IsInt()) || !std::isfinite(x.GetNumberAsDouble()) || x.GetNumberAsDouble() < 0.0)
                return fail(mw + ": KHR_materials_emissive_strength: emissiveStrength is not a number of 0 or more");
            emissive_strength = std::min(x.GetNumberAsDouble(), 1e6);
        }
    }
    if (!gm.emissiveFactor.empty()) {
        if (gm.emissiveFactor.size() != 3) return fail(mw + ": emissiveFactor is not 3 numbers");
        for (int c = 0; c < 3; ++c) {
            auto f = factor(gm.emissiveFactor[std::size_t(c)], "emissiveFactor", 1.0);
            if (!f) return f.err();
            md.emissive[c] = *f * float(emissive_strength);
        }
    }
    if (gm.alphaMode == "OPAQUE") md.alpha_mode = alpha_mode::opaque, md.diffuse.a = 1.0f;
    else if (gm.alphaMode == "MASK") md.alpha_mode = alpha_mode::mask;
    else if (gm.alphaMode == "BLEND") md.alpha_mode = alpha_mode::blend;
    else return fail(mw + ": alphaMode \"" + gm.alphaMode + "\" (OPAQUE, MASK or BLEND)");
    if (!std::isfinite(gm.alphaCutoff) || gm.alphaCutoff < 0.0) return fail(mw + ": alphaCutoff is not a number of 0 or more");
    md.alpha_cutoff = float(gm.alphaCutoff);
    md.double_sided = gm.doubleSided;
    return {};
}

status importer::read_targets(const tinygltf::Node& node, int n, const tinygltf::Primitive& prim, const std::string& where,
                              std::size_t base, std::size_t count, const glm::mat4& place, const glm::mat3& normal_place, mesh_data& mesh,
                              skeleton& s) {
    if (prim.targets.empty()) return {};
    const tinygltf::Mesh& gm = m_.meshes[std::size_t(node.mesh)];
    const std::size_t targets = prim.targets.size();
    if (targets > limits_.max_morph_targets)
        return fail(where + ": " + std::to_string(targets) + " morph targets (at most " + std::to_string(limits_.max_morph_targets) + ")");
    if (!gm.primitives.empty() && gm.primitives[0].targets.size() != targets)
        return fail(where + ": " + std::to_string(targets) + " morph targets; the mesh's first primitive has " +
                    std::to_string(gm.primitives[0].targets.size()));
    // The rest weights: the node's, else the mesh's, else zeros.
    const std::vector<double>& declared = !node.weights.empty() ? node.weights : gm.weights;
    if (!declared.empty() && declared.size() != targets)
        return fail(where + ": " + std::to_string(declared.size()) + " weights for " + std::to_string(targets) + " morph targets");
    const int keep = rig_.morph_base[std::size_t(n)];
    const glm::mat3 linear(place);
    for (std::size_t t = 0; t < targets; ++t) {
        const double w = declared.empty() ? 0.0 : declared[t];
        if (!std::isfinite(w)) return fail(where + ": morph weight " + std::to_string(t) + " is not a finite number");
        std::vector<glm::vec3> dp(count, glm::vec3(0.0f)), dn(count, glm::vec3(0.0f));
        for (const auto& [semantic, accessor] : prim.targets[t]) {
            if (semantic != "POSITION" && semantic != "NORMAL") continue;  // TANGENT deltas are not read
            const bool positions = semantic == "POSITION";
            const std::string what = where + " target " + std::to_string(t) + " " + semantic;
            std::size_t i = 0;
            if (status st = visit(accessor, TINYGLTF_TYPE_VEC3,
                                  {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_COMPONENT_TYPE_SHORT}, what,
                                  [&](std::size_t, const double* x) -> status {
                                      if (i >= count) return fail(what + ": more deltas than the primitive's " + std::to_string(count) + " vertices");
                                      const glm::vec3 d{static_cast<float>(x[0]), static_cast<float>(x[1]), static_cast<float>(x[2])};
                                      (positions ? dp : dn)[i++] = positions ? linear * d : normal_place * d;
                                      return {};
                                  });
                !st)
                return st;
            if (i != count) return fail(what + ": " + std::to_string(i) + " deltas for " + std::to_string(count) + " vertices");
        }
        // The vertices stand at the rest weights.
        for (std::size_t v = 0; v < count; ++v) {
            mesh.positions[base + v] += float(w) * dp[v];
            if (mesh.normals.size() > base + v) mesh.normals[base + v] += float(w) * dn[v];
        }
        if (keep < 0) continue;
        mesh_data::morph_target& target = mesh.morph_targets[std::size_t(keep) + t];
        target.positions.resize(base, glm::vec3(0.0f)), target.normals.resize(base, glm::vec3(0.0f));
        target.positions.insert(target.positions.end(), dp.begin(), dp.end());
        target.normals.insert(target.normals.end(), dn.begin(), dn.end());
        s.morph_rest[std::size_t(keep) + t] = float(w);
    }
    if (mesh.normals.size() >= base + count)
        for (std::size_t v = base; v < base + count; ++v)
            if (glm::length(mesh.normals[v]) > 1e-12f) mesh.normals[v] = glm::normalize(mesh.normals[v]);
    return {};
}

status importer::build_mesh(animated_model& out) {
    // A rigged model when the file has a skin, or animates a mesh node or a node above one: every
    // mesh node joins one skeleton, a skinned one through its skin's joints (each skin's joints
    // their own palette entries), an unskinned one as a rigid joint of its own node, so props,
    // hair and clothes beside a character follow their nodes' animation in one palette.
    if (status st = build_rig(out); !st) return st;
    const bool rigged = !out.skeleton.nodes.empty();
    mesh_data& mesh = out.mesh;
    // What the scene's nodes place, from the accessors' declared counts, before anything is read:
    // a mesh named by many nodes is placed (and costs) as many times.
    auto declared = [&](int accessor) -> std::uint64_t {
        return accessor >= 0 && std::size_t(accessor) < m_.accessors.size() ? m_.accessors[std::size_t(accessor)].count : 0;
    };
    std::uint64_t placed_vertices = 0, placed_indices = 0;
    for (int n : order_) {
        const tinygltf::Node& node = m_.nodes[std::size_t(n)];
        if (node.mesh < 0 || std::size_t(node.mesh) >= m_.meshes.size()) continue;
        for (const tinygltf::Primitive& prim : m_.meshes[std::size_t(node.mesh)].primitives) {
            const auto pos = prim.attributes.find("POSITION");
            const std::uint64_t v = pos == prim.attributes.end() ? 0 : declared(pos->second);
            placed_vertices = saturating_add(placed_vertices, v);
            placed_indices = saturating_add(placed_indices, prim.indices >= 0 ? declared(prim.indices) : v);
        }
    }
    if (placed_vertices > limits_.max_vertices)
        return fail("the scene's nodes place " + std::to_string(placed_vertices) + " vertices (at most " +
                    std::to_string(limits_.max_vertices) + ")");
    if (placed_indices > limits_.max_indices)
        return fail("the scene's nodes place " + std::to_string(placed_indices) + " indices (at most " +
                    std::to_string(limits_.max_indices) + ")");
    // A normal texture asks for tangents (generated ones may split a vertex in two: twice theirs).
    const bool normal_mapped = std::any_of(m_.materials.begin(), m_.materials.end(),
                                           [](const tinygltf::Material& gm) { return gm.normalTexture.index >= 0; });
    const std::uint64_t vertex_bytes = sizeof(glm::vec3) * 2 + sizeof(glm::vec2) + (rigged ? sizeof(glm::u16vec4) + sizeof(glm::vec4) : 0) +
                                       (normal_mapped ? 2 * sizeof(glm::vec4) : 0);
    if (status st = budget_.charge(saturating_add(saturating_mul(placed_vertices, vertex_bytes), saturating_mul(placed_indices, 4)),
                                   "the mesh (" + std::to_string(placed_vertices) + " vertices, " + std::to_string(placed_indices) + " indices)");
        !st)
        return st;
    // Morph targets: kept (the model's targets, in node order) where a clip animates the node's
    // weights in a rigged model; elsewhere the rest weights are applied to the vertices and the
    // targets dropped. The vertices hold the rest weights either way (a pose adds the rest).
    rig_.morph_base.assign(m_.nodes.size(), -1);
    std::uint32_t morph_total = 0;
    for (int n : order_) {
        const tinygltf::Node& node = m_.nodes[std::size_t(n)];
        if (node.mesh < 0 || std::size_t(node.mesh) >= m_.meshes.size() || !rigged || !rig_.weights_animated.count(n)) continue;
        const tinygltf::Mesh& gm = m_.meshes[std::size_t(node.mesh)];
        const std::size_t targets = gm.primitives.empty() ? 0 : gm.primitives[0].targets.size();
        if (targets == 0) continue;
        if (morph_total + targets > limits_.max_morph_targets)
            return fail("node " + std::to_string(n) + ": more than " + std::to_string(limits_.max_morph_targets) + " animated morph targets in all");
        rig_.morph_base[std::size_t(n)] = int(morph_total);
        morph_total += std::uint32_t(targets);
    }
    if (morph_total)
        if (status st = budget_.charge(saturating_mul(saturating_mul(placed_vertices, morph_total), 2 * sizeof(glm::vec3)),
                                       "the morph targets (" + std::to_string(morph_total) + " of " + std::to_string(placed_vertices) + " vertices)");
            !st)
            return st;
    mesh.morph_targets.resize(morph_total);
    out.skeleton.morph_rest.assign(morph_total, 0.0f);
    // glTF material (last: none) -> mesh_data material, for meshes and (second half) attachments.
    std::vector<int> material_of(2 * (m_.materials.size() + 1), -1);
    // The nodes that are a skin's joints: an unskinned mesh below one is an attachment.
    std::vector<char> joint_node(m_.nodes.size(), 0);
    if (rigged)
        for (const tinygltf::Skin& sk : m_.skins)
            for (int j : sk.joints)
                if (j >= 0 && std::size_t(j) < joint_node.size()) joint_node[std::size_t(j)] = 1;
    bool all_normals = true, any_uvs = false, all_tangents = true;
    for (int n : order_) {
        const tinygltf::Node& node = m_.nodes[std::size_t(n)];
        if (node.mesh < 0) continue;
        if (std::size_t(node.mesh) >= m_.meshes.size())
            return fail("node " + std::to_string(n) + ": mesh " + std::to_string(node.mesh) + " does not exist");
        // A skinned mesh is placed by its skin (the node's own transform does not apply); a rigid
        // one by its node, at rest, and posed by its joint (global pose times global rest^-1).
        const tinygltf::Mesh& gm = m_.meshes[std::size_t(node.mesh)];
        const int skin = rigged ? node.skin : -1;
        const glm::mat4 place = skin >= 0 ? rig_.skin_place[std::size_t(skin)] : global_[std::size_t(n)];
        const glm::mat3 normal_place = glm::transpose(glm::inverse(glm::mat3(place)));
        for (std::size_t p = 0; p < gm.primitives.size(); ++p) {
            const tinygltf::Primitive& prim = gm.primitives[p];
            const std::string where = "mesh " + std::to_string(node.mesh) + (gm.name.empty() ? "" : " '" + gm.name + "'") +
                                      " primitive " + std::to_string(p);
            if (prim.mode != -1 && prim.mode != TINYGLTF_MODE_TRIANGLES)
                return fail(where + ": mode " + std::to_string(prim.mode) + " (triangles, mode 4, only)");
            auto attribute = [&](const char* a) { auto it = prim.attributes.find(a); return it == prim.attributes.end() ? -1 : it->second; };
            if (attribute("POSITION") < 0) return fail(where + ": no POSITION");
            const std::size_t count = declared(attribute("POSITION"));
            const std::size_t base = mesh.positions.size();
            if (base + count > limits_.max_vertices)
                return fail(where + ": more than " + std::to_string(limits_.max_vertices) + " vertices in all");
            // Each attribute is visited into the mesh's arrays: nothing the accessor's size besides them.
            // KHR_mesh_quantization: positions, normals and texture coordinates may be integers
            // (normalized or not), which the node's transform (or the texture transform) scales.
            if (status st = visit(attribute("POSITION"), TINYGLTF_TYPE_VEC3,
                                  {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                   TINYGLTF_COMPONENT_TYPE_SHORT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                                  where + " POSITION",
                                  [&](std::size_t, const double* x) {
                                      mesh.positions.push_back(glm::vec3(place * glm::vec4(x[0], x[1], x[2], 1.0)));
                                      return status{};
                                  });
                !st)
                return st;
            // An attribute's count is compared with the positions' before it is read.
            auto same_count = [&](int accessor, const char* what) -> status {
                if (declared(accessor) != count)
                    return fail(where + ": " + std::to_string(declared(accessor)) + " " + what + " for " + std::to_string(count) + " positions");
                return {};
            };
            if (attribute("NORMAL") >= 0) {
                if (status st = same_count(attribute("NORMAL"), "normals"); !st) return st;
                mesh.normals.resize(base);
                if (status st = visit(attribute("NORMAL"), TINYGLTF_TYPE_VEC3,
                                      {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_COMPONENT_TYPE_SHORT},
                                      where + " NORMAL",
                                      [&](std::size_t, const double* x) {
                                          const glm::vec3 v = normal_place * glm::vec3(x[0], x[1], x[2]);
                                          mesh.normals.push_back(glm::length(v) > 1e-12f ? glm::normalize(v) : glm::vec3(0, 1, 0));
                                          return status{};
                                      });
                    !st)
                    return st;
            } else {
                all_normals = false;
            }
            if (attribute("TANGENT") >= 0 && normal_mapped) {
                if (status st = same_count(attribute("TANGENT"), "tangents"); !st) return st;
                mesh.tangents.resize(base);
                const glm::mat3 tangent_place(place);
                if (status st = visit(attribute("TANGENT"), TINYGLTF_TYPE_VEC4,
                                      {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_COMPONENT_TYPE_SHORT},
                                      where + " TANGENT",
                                      [&](std::size_t, const double* x) {
                                          const glm::vec3 v = tangent_place * glm::vec3(x[0], x[1], x[2]);
                                          const float w = x[3] < 0.0 ? -1.0f : 1.0f;
                                          mesh.tangents.push_back(glm::length(v) > 1e-12f ? glm::vec4(glm::normalize(v), w) : glm::vec4(1, 0, 0, w));
                                          return status{};
                                      });
                    !st)
                    return st;
            } else {
                all_tangents = false;
            }
            if (attribute("TEXCOORD_0") >= 0) {
                if (status st = same_count(attribute("TEXCOORD_0"), "texture coordinates"); !st) return st;
                mesh.uvs.resize(base);
                // The material's texture transform, then glTF's v (down the image) as Pace's (row 0
                // at the bottom).
                auto uv_place = uv_transform(prim.material);
                if (!uv_place) return uv_place.err();
                const glm::mat3 uv_matrix = *uv_place;
                if (status st = visit(attribute("TEXCOORD_0"), TINYGLTF_TYPE_VEC2,
                                      {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                       TINYGLTF_COMPONENT_TYPE_SHORT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                                      where + " TEXCOORD_0", [&](std::size_t, const double* x) {
                                          const glm::vec3 uv = uv_matrix * glm::vec3(float(x[0]), float(x[1]), 1.0f);
                                          mesh.uvs.push_back({uv.x, 1.0f - uv.y});
                                          return status{};
                                      });
                    !st)
                    return st;
                any_uvs = true;
            }
            if (status st = read_targets(node, n, prim, where, base, count, place, normal_place, mesh, out.skeleton); !st) return st;
            if (rigged && skin < 0) {
                const auto j = std::uint16_t(rig_.rigid_joint[std::size_t(n)]);
                mesh.joints.insert(mesh.joints.end(), count, glm::u16vec4(j, 0, 0, 0));
                mesh.weights.insert(mesh.weights.end(), count, glm::vec4(1, 0, 0, 0));
            }
            if (skin >= 0) {
                const std::uint32_t joints = std::uint32_t(m_.skins[std::size_t(skin)].joints.size());
                const auto joint_base = std::uint16_t(rig_.skin_base[std::size_t(skin)]);
                if (attribute("JOINTS_0") < 0 || attribute("WEIGHTS_0") < 0) return fail(where + ": a skinned primitive without JOINTS_0 and WEIGHTS_0");
                if (status st = same_count(attribute("JOINTS_0"), "joint sets"); !st) return st;
                if (status st = same_count(attribute("WEIGHTS_0"), "weight sets"); !st) return st;
                // The joints as they are stored (u8 or u16), then the weights beside them.
                std::vector<glm::u16vec4> stored;
                stored.reserve(count);
                if (status st = visit(attribute("JOINTS_0"), TINYGLTF_TYPE_VEC4,
                                      {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT}, where + " JOINTS_0",
                                      [&](std::size_t, const double* x) {
                                          stored.emplace_back(std::uint16_t(x[0]), std::uint16_t(x[1]), std::uint16_t(x[2]), std::uint16_t(x[3]));
                                          return status{};
                                      });
                    !st)
                    return st;
                if (status st = visit(attribute("WEIGHTS_0"), TINYGLTF_TYPE_VEC4,
                                      {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                                      where + " WEIGHTS_0", [&](std::size_t i, const double* w) -> status {
                    glm::u16vec4 ji(0);
                    glm::vec4 wi(0.0f);
                    double sum = 0;
                    for (int k = 0; k < 4; ++k) {
                        const double weight = w[k];
                        const double joint = stored[i][k];
                        if (weight < 0) return fail(where + " WEIGHTS_0: vertex " + std::to_string(i) + " has a negative weight");
                        if (weight > 0 && joint >= joints)
                            return fail(where + " JOINTS_0: vertex " + std::to_string(i) + " names joint " + std::to_string(int(joint)) +
                                        "; the skin has " + std::to_string(joints));
                        if (weight > 0) ji[k] = std::uint16_t(joint_base + joint), wi[k] = float(weight);
                        sum += weight;
                    }
                    if (std::fabs(sum - 1.0) > 0.02)
                        return fail(where + " WEIGHTS_0: vertex " + std::to_string(i) + "'s weights sum to " + std::to_string(sum) + ", not 1");
                    mesh.joints.push_back(ji);
                    mesh.weights.push_back(wi / float(sum));
                    return {};
                });
                    !st)
                    return st;
            }
            // Indices: the accessor's, or the vertices in order.
            std::vector<std::uint32_t> indices;
            if (prim.indices >= 0) {
                indices.reserve(declared(prim.indices));
                if (status st = visit(prim.indices, TINYGLTF_TYPE_SCALAR,
                                      {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                                      where + " indices", [&](std::size_t, const double* x) -> status {
                                          if (x[0] >= double(count))
                                              return fail(where + " indices: index " + std::to_string(std::uint64_t(x[0])) + " past its " +
                                                          std::to_string(count) + " vertices");
                                          indices.push_back(std::uint32_t(base + std::size_t(x[0])));
                                          return {};
                                      });
                    !st)
                    return st;
            } else {
                for (std::size_t i = 0; i < count; ++i) indices.push_back(std::uint32_t(base + i));
            }
            if (indices.size() % 3 != 0) return fail(where + ": " + std::to_string(indices.size()) + " indices, not whole triangles");
            // A triangle with a corner twice covers no pixel: it is left out, so a file of millions
            // of them costs nothing downstream (normals, levels of detail, impostors).
            std::size_t kept = 0;
            for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
                const std::uint32_t a = indices[t], b = indices[t + 1], c = indices[t + 2];
                if (a == b || b == c || a == c) continue;
                indices[kept++] = a, indices[kept++] = b, indices[kept++] = c;
            }
            indices.resize(kept);
            if (indices.empty()) continue;
            if (mesh.indices.size() + indices.size() > limits_.max_indices)
                return fail(where + ": more than " + std::to_string(limits_.max_indices) + " indices in all");
            // Its material.
            const int gmat = prim.material;
            if (gmat >= int(m_.materials.size())) return fail(where + ": material " + std::to_string(gmat) + " does not exist");
            // A mesh attached to a joint of a skinned mesh (a hat, a bag, a sword: unskinned, below a
            // joint) keeps its materials apart, marked, so that variants may leave it out.
            bool attached = false;
            if (rigged && skin < 0)
                for (int at = parent_[std::size_t(n)]; at >= 0 && !attached; at = parent_[std::size_t(at)]) attached = joint_node[std::size_t(at)] != 0;
            const std::size_t own = gmat < 0 ? m_.materials.size() : std::size_t(gmat);
            const std::size_t slot = own + (attached ? m_.materials.size() + 1 : 0);
            if (material_of[slot] < 0) {
                material_data md{.name = gmat < 0 ? "default" : m_.materials[own].name};
                if (md.name.empty()) md.name = "material " + std::to_string(gmat);
                if (attached) md.name += " (attachment)", md.attachment = true;
                md.diffuse = glm::vec4(1.0f);
                md.metallic_roughness = true;  // glTF's default material: white, metallic 1, roughness 1
                md.metallic = 1.0f;
                if (gmat >= 0)
                    if (status st = read_material(gmat, md); !st) return st;
                material_of[slot] = int(mesh.materials.size());
                mesh.materials.push_back(std::move(md));
            }
            // A run of primitives of one material is one submesh (a file of many nodes sharing a
            // mesh is one draw, not one job each); distinct materials are bounded.
            const auto material = std::uint32_t(material_of[slot]);
            if (!mesh.submeshes.empty() && mesh.submeshes.back().material == material &&
                mesh.submeshes.back().first_index + mesh.submeshes.back().index_count == mesh.indices.size())
                mesh.submeshes.back().index_count += std::uint32_t(indices.size());
            else if (mesh.submeshes.size() == limits_.max_submeshes)
                return fail(where + ": more than " + std::to_string(limits_.max_submeshes) + " submeshes (runs of primitives of one material)");
            else
                mesh.submeshes.push_back({std::uint32_t(mesh.indices.size()), std::uint32_t(indices.size()), material});
            mesh.indices.insert(mesh.indices.end(), indices.begin(), indices.end());
        }
    }
    if (mesh.positions.empty() || mesh.indices.empty()) return fail("no triangles in the scene's meshes");
    // A mesh of no extent (every vertex at one point) draws nothing, and one placed past a float's
    // range draws garbage: both are refused.
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    for (const glm::vec3& p : mesh.positions) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            return fail("a vertex placed by its node is not a finite point");
        lo = glm::min(lo, p), hi = glm::max(hi, p);
    }
    if (hi == lo) return fail("the scene's meshes have no extent: every vertex is at (" + std::to_string(lo.x) + ", " +
                              std::to_string(lo.y) + ", " + std::to_string(lo.z) + ")");
    // The dequantizations taken out of the placed skins' inverse bind matrices.
    for (std::size_t sk = 0; sk < rig_.skin_place.size(); ++sk) {
        if (rig_.skin_place[sk] == glm::mat4(1.0f) || rig_.skin_base[sk] < 0) continue;
        const glm::mat4 unplace = glm::inverse(rig_.skin_place[sk]);
        const std::size_t base = std::size_t(rig_.skin_base[sk]);
        for (std::size_t j = 0; j < m_.skins[sk].joints.size(); ++j) out.skeleton.inverse_bind[base + j] = out.skeleton.inverse_bind[base + j] * unplace;
    }
    for (mesh_data::morph_target& t : mesh.morph_targets)
        t.positions.resize(mesh.positions.size(), glm::vec3(0.0f)), t.normals.resize(mesh.positions.size(), glm::vec3(0.0f));
    if (any_uvs) mesh.uvs.resize(mesh.positions.size(), glm::vec2(0.0f));
    if (!all_normals) {
        mesh.normals.clear();
        fill_normals(mesh);
    }
    // Tangents where a normal texture needs them: the file's, or generated (glTF asks for
    // MikkTSpace's construction from the normals and texture coordinates) when any primitive has
    // none, or its normals were generated.
    if (!normal_mapped || !any_uvs) {
        if (normal_mapped) log(log_level::warning, log_code::invalid_argument, file_ + ": a normal texture without TEXCOORD_0 is not applied");
        mesh.tangents.clear();
        for (material_data& md : mesh.materials) md.normal_image.reset();
    } else if (!all_tangents || !all_normals || mesh.tangents.size() != mesh.positions.size()) {
        mesh.tangents.clear();
        fill_tangents(mesh);
    }
    return {};
}

status importer::build_rig(animated_model& out) {
    rig_.skin_base.assign(m_.skins.size(), -1);
    rig_.skin_place.assign(m_.skins.size(), glm::mat4(1.0f));
    rig_.rigid_joint.assign(m_.nodes.size(), -1);
    // Which nodes animation moves, and which meshes sit at or below them.
    std::vector<char> animated(m_.nodes.size(), 0), in(m_.nodes.size(), 0);
    for (const tinygltf::Animation& ga : m_.animations)
        for (const tinygltf::AnimationChannel& ch : ga.channels)
            if (ch.target_node >= 0 && std::size_t(ch.target_node) < m_.nodes.size() &&
                (ch.target_path == "translation" || ch.target_path == "rotation" || ch.target_path == "scale" || ch.target_path == "weights"))
                animated[std::size_t(ch.target_node)] = 1;
    for (const tinygltf::Animation& ga : m_.animations)
        for (const tinygltf::AnimationChannel& ch : ga.channels)
            if (ch.target_node >= 0 && std::size_t(ch.target_node) < m_.nodes.size() && ch.target_path == "weights")
                rig_.weights_animated.insert(ch.target_node);
    bool rigged = false;
    std::vector<int> skins;  // in the order nodes first use them
    for (int n : order_) {
        const tinygltf::Node& node = m_.nodes[std::size_t(n)];
        if (node.mesh < 0) continue;
        if (node.skin >= 0) {
            if (std::size_t(node.skin) >= m_.skins.size())
                return fail("node " + std::to_string(n) + ": skin " + std::to_string(node.skin) + " does not exist");
            if (std::find(skins.begin(), skins.end(), node.skin) == skins.end()) skins.push_back(node.skin);
            rigged = true;
        }
        for (int at = n; at >= 0 && !rigged; at = parent_[std::size_t(at)]) rigged = animated[std::size_t(at)] != 0;
    }
    if (!rigged) return {};
    // The skeleton's nodes: every skin's joints, every mesh node, and every node above them.
    std::uint64_t joints = 0;
    for (int sk : skins) {
        const tinygltf::Skin& s = m_.skins[std::size_t(sk)];
        const std::string where = "skin " + std::to_string(sk);
        if (s.joints.empty()) return fail(where + ": no joints");
        for (int j : s.joints) {
            if (j < 0 || std::size_t(j) >= m_.nodes.size()) return fail(where + ": joint node " + std::to_string(j) + " does not exist");
            for (int at = j; at >= 0; at = parent_[std::size_t(at)]) in[std::size_t(at)] = 1;
        }
        joints += s.joints.size();
    }
    // A mesh node that animation moves (its node or one above) is a rigid joint of its node;
    // the others share one joint that never moves.
    auto moves = [&](int n) {
        for (int at = n; at >= 0; at = parent_[std::size_t(at)])
            if (animated[std::size_t(at)]) return true;
        return false;
    };
    bool still = false;
    for (int n : order_)
        if (m_.nodes[std::size_t(n)].mesh >= 0 && m_.nodes[std::size_t(n)].skin < 0) {
            if (!moves(n)) {
                still = true;
                continue;
            }
            for (int at = n; at >= 0; at = parent_[std::size_t(at)]) in[std::size_t(at)] = 1;
            ++joints;
        }
    joints += still;
    if (joints > limits_.max_joints)
        return fail("the skins and rigid meshes need " + std::to_string(joints) + " joints (at most " + std::to_string(limits_.max_joints) + ")");
    skeleton_index_.assign(m_.nodes.size(), -1);
    for (int n : order_)
        if (in[std::size_t(n)]) {
            skeleton_index_[std::size_t(n)] = int(out.skeleton.nodes.size());
            auto rest = rest_of(n);
            if (!rest) return rest.err();
            const int p = parent_[std::size_t(n)];
            out.skeleton.nodes.push_back({m_.nodes[std::size_t(n)].name.empty() ? "node " + std::to_string(n) : m_.nodes[std::size_t(n)].name,
                                          p >= 0 ? skeleton_index_[std::size_t(p)] : -1, *rest});
        }
    // Each skin's joints, with its inverse bind matrices.
    for (int sk : skins) {
        const tinygltf::Skin& s = m_.skins[std::size_t(sk)];
        const std::string where = "skin " + std::to_string(sk);
        rig_.skin_base[std::size_t(sk)] = int(out.skeleton.joint_nodes.size());
        std::set<int> seen;
        for (int j : s.joints) {
            if (skeleton_index_[std::size_t(j)] < 0) return fail(where + ": joint node " + std::to_string(j) + " is not in the scene");
            if (!seen.insert(j).second) return fail(where + ": joint node " + std::to_string(j) + " appears twice");
            out.skeleton.joint_nodes.push_back(std::uint32_t(skeleton_index_[std::size_t(j)]));
        }
        if (s.inverseBindMatrices >= 0) {
            auto ibm = read(s.inverseBindMatrices, TINYGLTF_TYPE_MAT4, {TINYGLTF_COMPONENT_TYPE_FLOAT}, where + " inverseBindMatrices");
            if (!ibm) return ibm.err();
            if (ibm->size() / 16 < s.joints.size())
                return fail(where + ": " + std::to_string(ibm->size() / 16) + " inverse bind matrices for " + std::to_string(s.joints.size()) + " joints");
            for (std::size_t j = 0; j < s.joints.size(); ++j) {
                glm::mat4 m;
                for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = float((*ibm)[16 * j + std::size_t(i)]);
                out.skeleton.inverse_bind.push_back(m);
            }
        } else {
            out.skeleton.inverse_bind.insert(out.skeleton.inverse_bind.end(), s.joints.size(), glm::mat4(1.0f));
        }
        // The character as it stands: each joint's rest transform times its inverse bind matrix,
        // B_j, places a vertex bound to it. For most files every B_j is the identity; a packer
        // that quantizes the vertices (KHR_mesh_quantization: gltfpack, glTF-Transform) folds the
        // dequantizing transform into the inverse bind matrices, so every B_j is that transform.
        // When every B_j of the skin is one matrix B, its vertices are placed by B and each of its
        // inverse bind matrices takes B^-1: the skinned result is the same to rounding, and the
        // bind pose Pace draws unskinned, its levels of detail and impostors are the character's
        // own size.
        const std::size_t base = std::size_t(rig_.skin_base[std::size_t(sk)]);
        const glm::mat4 first = global_[std::size_t(s.joints[0])] * out.skeleton.inverse_bind[base];
        bool same = true;
        for (std::size_t j = 1; j < s.joints.size() && same; ++j) {
            const glm::mat4 b = global_[std::size_t(s.joints[j])] * out.skeleton.inverse_bind[base + j];
            for (int c = 0; c < 4; ++c) {
                const float scale = std::max({std::fabs(first[c].x), std::fabs(first[c].y), std::fabs(first[c].z), std::fabs(first[c].w)});
                for (int r = 0; r < 4; ++r) same = same && std::fabs(b[c][r] - first[c][r]) <= 1e-5f * std::max(scale, 1e-30f);
            }
        }
        if (same && std::isfinite(glm::determinant(first)) && std::fabs(glm::determinant(first)) > 1e-30f)
            rig_.skin_place[std::size_t(sk)] = first;
    }
    // The joint of the meshes nothing moves: a node of its own, at the origin for ever.
    int still_joint = -1;
    if (still) {
        still_joint = int(out.skeleton.joint_nodes.size());
        out.skeleton.joint_nodes.push_back(std::uint32_t(out.skeleton.nodes.size()));
        out.skeleton.nodes.push_back({"(still meshes)", -1, {}});
        out.skeleton.inverse_bind.push_back(glm::mat4(1.0f));
    }
    // Each unskinned mesh node animation moves, a rigid joint of its own node: its vertices
    // placed at rest, its inverse bind the inverse of its rest transform.
    for (int n : order_) {
        if (m_.nodes[std::size_t(n)].mesh < 0 || m_.nodes[std::size_t(n)].skin >= 0) continue;
        if (!moves(n)) {
            rig_.rigid_joint[std::size_t(n)] = still_joint;
            continue;
        }
        rig_.rigid_joint[std::size_t(n)] = int(out.skeleton.joint_nodes.size());
        out.skeleton.joint_nodes.push_back(std::uint32_t(skeleton_index_[std::size_t(n)]));
        const glm::mat4 rest = global_[std::size_t(n)];
        if (!std::isfinite(glm::determinant(rest)) || std::fabs(glm::determinant(rest)) < 1e-30f)
            return fail("node " + std::to_string(n) + ": its transform at rest cannot be inverted (a zero scale)");
        out.skeleton.inverse_bind.push_back(glm::inverse(rest));
    }
    return {};
}

status importer::build_clips(animated_model& out) {
    std::uint64_t keys = 0;
    for (std::size_t a = 0; a < m_.animations.size(); ++a) {
        const tinygltf::Animation& ga = m_.animations[a];
        animation_clip clip{ga.name.empty() ? "animation " + std::to_string(a) : ga.name, 0.0f, {}};
        for (std::size_t c = 0; c < ga.channels.size(); ++c) {
            const tinygltf::AnimationChannel& ch = ga.channels[c];
            const std::string where = "animation " + std::to_string(a) + " channel " + std::to_string(c);
            if (ch.target_node < 0 || std::size_t(ch.target_node) >= m_.nodes.size())
                return fail(where + ": target node " + std::to_string(ch.target_node) + " does not exist");
            const int node = skeleton_index_.empty() ? -1 : skeleton_index_[std::size_t(ch.target_node)];
            if (node < 0) continue;  // moves nothing the skin follows
            channel_path path;
            int type = TINYGLTF_TYPE_VEC3;
            if (ch.target_path == "translation") path = channel_path::translation;
            else if (ch.target_path == "scale") path = channel_path::scale;
            else if (ch.target_path == "rotation") path = channel_path::rotation, type = TINYGLTF_TYPE_VEC4;
            else if (ch.target_path == "weights") path = channel_path::weights, type = TINYGLTF_TYPE_SCALAR;
            else continue;
            // Morph weights: one scalar a target a key, kept where the node's targets are.
            const int morph = ch.target_path == "weights" ? rig_.morph_base[std::size_t(ch.target_node)] : 0;
            if (morph < 0) continue;
            if (out.skeleton.nodes[std::size_t(node)].rest.matrix)
                return fail(where + ": node " + std::to_string(ch.target_node) + " has a matrix, which animations may not target");
            if (ch.sampler < 0 || std::size_t(ch.sampler) >= ga.samplers.size())
                return fail(where + ": sampler " + std::to_string(ch.sampler) + " does not exist");
            const tinygltf::AnimationSampler& sm = ga.samplers[std::size_t(ch.sampler)];
            animation_channel out_channel{std::uint32_t(node), path};
            if (sm.interpolation == "LINEAR") out_channel.interpolation = interpolation::linear;
            else if (sm.interpolation == "STEP") out_channel.interpolation = interpolation::step;
            else if (sm.interpolation == "CUBICSPLINE") out_channel.interpolation = interpolation::cubic_spline;
            else return fail(where + ": interpolation '" + sm.interpolation + "' (LINEAR, STEP or CUBICSPLINE)");
            auto times = read(sm.input, TINYGLTF_TYPE_SCALAR, {TINYGLTF_COMPONENT_TYPE_FLOAT}, where + " input");
            if (!times) return times.err();
            auto values = read(sm.output, type,
                               path == channel_path::rotation
                                   ? std::initializer_list<int>{TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE,
                                                                TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_SHORT,
                                                                TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT}
                                   : std::initializer_list<int>{TINYGLTF_COMPONENT_TYPE_FLOAT},
                               where + " output");
            if (!values) return values.err();
            const std::size_t per_key = out_channel.interpolation == interpolation::cubic_spline ? 3 : 1;
            // A weights channel's output holds one scalar a morph target a key; the others a vector.
            const bool weights = path == channel_path::weights;
            const std::size_t n = weights ? m_.meshes[std::size_t(m_.nodes[std::size_t(ch.target_node)].mesh)].primitives[0].targets.size()
                                          : std::size_t(components_of(type));
            if (values->size() != times->size() * per_key * n)
                return fail(where + ": " + std::to_string(values->size() / n) + " output values for " + std::to_string(times->size()) +
                            " keys (" + (per_key == 3 ? "three" : "one") + " a key" + (weights ? ", of " + std::to_string(n) + " morph targets" : "") + ")");
            keys += times->size();
            if (keys > limits_.max_keys) return fail("more than " + std::to_string(limits_.max_keys) + " animation keys");
            for (std::size_t k = 0; k < times->size(); ++k) {
                const double t = (*times)[k];
                if (t < 0 || (k > 0 && t <= (*times)[k - 1]))
                    return fail(where + " input: key " + std::to_string(k) + "'s time " + std::to_string(t) + " is not after the one before");
                out_channel.times.push_back(float(t));
            }
            clip.duration = std::max(clip.duration, out_channel.times.back());
            // Four components a channel: a weights channel of more targets is split four by four,
            // so the samplers of translations and rotations serve it.
            for (std::size_t first = 0; first < n; first += 4) {
                animation_channel part = out_channel;
                part.first_target = weights ? std::uint32_t(morph) + std::uint32_t(first) : 0;
                for (std::size_t v = 0; v < values->size() / n; ++v) {
                    glm::vec4 x(0.0f);
                    for (std::size_t i = 0; i < 4 && first + i < n; ++i) x[int(i)] = float((*values)[v * n + first + i]);
                    part.values.push_back(x);
                }
                clip.channels.push_back(std::move(part));
            }
        }
        if (!out.skeleton.nodes.empty()) out.clips.push_back(std::move(clip));
    }
    if (!m_.animations.empty() && out.skeleton.nodes.empty())
        log(log_level::warning, log_code::invalid_argument, file_ + ": its animations move no mesh; the meshes stand still");
    return {};
}

result<animated_model> importer::run() {
    if (status st = check_hierarchy(); !st) return st.err();
    animated_model out;
    if (status st = build_mesh(out); !st) return st.err();
    if (status st = build_clips(out); !st) return st.err();
    return out;
}

}  // namespace

namespace {

constexpr std::uint32_t glb_magic = 0x46546c67, glb_json = 0x4e4f534a, glb_bin = 0x004e4942;  // "glTF", "JSON", "BIN\0"

std::uint32_t le32(const unsigned char* p) {
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

// A .glb's header and chunks, checked against the bytes there are (tinygltf 2.7 checks a chunk's
// length without its 8-byte header and reads past the end): version 2, a length no longer than
// the file, a JSON chunk first and at most a BIN chunk after it, each inside the file.
result<std::string_view> glb_json_chunk(std::span<const std::byte> bytes, const std::string& file) {
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    auto bad = [&](const std::string& why) { return make_error(log_code::parse_error, file + ": " + why); };
    if (bytes.size() < 20) return bad("a GLB of " + std::to_string(bytes.size()) + " bytes, shorter than its headers");
    if (const std::uint32_t version = le32(data + 4); version != 2)
        return bad("GLB version " + std::to_string(version) + " (Pace reads glTF 2.0, GLB version 2)");
    const std::uint64_t length = le32(data + 8);
    if (length < 20 || length > bytes.size())  // under 20, `length - 20` below would wrap
        return bad("the GLB header says " + std::to_string(length) + " bytes; the file has " + std::to_string(bytes.size()) +
                   " (and its headers 20)");
    const std::uint64_t json_length = le32(data + 12);
    if (le32(data + 16) != glb_json) return bad("the GLB's first chunk is not JSON");
    if (json_length > length - 20) return bad("a GLB whose JSON chunk (" + std::to_string(json_length) + " bytes) is cut short");
    const std::uint64_t next = 20 + ((json_length + 3) & ~std::uint64_t(3));
    if (next + 8 <= length) {
        const std::uint64_t bin_length = le32(data + next);
        if (le32(data + next + 4) != glb_bin) return bad("the GLB's second chunk is not BIN");
        if (bin_length > length - next - 8)
            return bad("the GLB's BIN chunk says " + std::to_string(bin_length) + " bytes; " + std::to_string(length - next - 8) +
                       " follow its header");
    }
    return std::string_view(reinterpret_cast<const char*>(data + 20), std::size_t(json_length));
}

// The extensions Pace reads: a file may require them.
bool readable_extension(const std::string& e) {
    return e == "KHR_mesh_quantization" || e == "EXT_meshopt_compression" || e == "KHR_texture_transform" ||
           e == "KHR_materials_emissive_strength";
}

}  // namespace

result<animated_model> import_gltf_bytes(std::span<const std::byte> bytes, std::string_view name, const std::filesystem::path& path,
                                         const gltf_limits& limits) {
    const std::string file(name);
    if (bytes.size() > max_gltf_bytes) return make_error(log_code::input_too_large, file + ": larger than the glTF limit");
    memory_account budget(file, limits.memory_budget);
    if (status s = budget.charge(bytes.size(), "the file's bytes"); !s) return s.err();
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    const bool binary = bytes.size() >= 4 && le32(data) == glb_magic;
    // The JSON: all of a .gltf, a .glb's first chunk.
    std::string_view json(reinterpret_cast<const char*>(data), bytes.size());
    if (binary) {
        auto chunk = glb_json_chunk(bytes, file);
        if (!chunk) return chunk.err();
        json = *chunk;
    }
    const gltf_prescan scan = prescan_gltf_json(json, limits.max_json_depth);
    if (scan.depth > limits.max_json_depth)
        return make_error(log_code::parse_error, file + ": JSON nested more than " + std::to_string(limits.max_json_depth) + " deep");
    if (!scan.problem.empty()) return make_error(log_code::parse_error, file + ": " + scan.problem);
    for (const std::string& e : scan.extensions_required)
        if (!readable_extension(e))
            return make_error(log_code::unsupported, file + ": requires the extension " + printable(e) + ", which Pace does not read");
    if (status s = budget.charge(scan.dom_bytes(), "its JSON (" + std::to_string(scan.values) + " values) parsed"); !s) return s.err();
    // EXT_meshopt_compression's fallback buffers declared empty before tinygltf checks them.
    auto prepared = meshopt_prepare(bytes, binary, json, budget, file);
    if (!prepared) return prepared.err();
    const unsigned char* load = *prepared ? (*prepared)->data() : data;
    const std::size_t load_size = *prepared ? (*prepared)->size() : bytes.size();
    file_access access{path, {}};
    image_loader images{file, budget, {}, {}, {}, {}};
    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks({&file_exists, &expand_path, &read_whole_file, &write_whole_file, &access});
    loader.SetImageLoader(&load_image, &images);
    tinygltf::Model model;
    std::string err, warn;
    const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, load, unsigned(load_size), "")
                           : loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(load), unsigned(load_size), "");
    if (!ok) {
        std::string why = !access.problem.empty() ? access.problem : !images.problem.empty() ? images.problem : err;
        while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
        return make_error(log_code::parse_error, file + ": " + printable(why.empty() ? "not a glTF 2.0 file" : why));
    }
    prepared->reset();
    if (status s = meshopt_decode(model, budget, file); !s) return s.err();
    take_view_images(images, model);
    // An extension the file uses but does not require changes what it looks like, not whether it
    // can be drawn: Pace says it is skipped.
    for (const std::string& e : model.extensionsUsed)
        if (!readable_extension(e))
            log(log_level::warning, log_code::unsupported, file + ": the extension " + printable(e) + " is not read; what it adds is left out");
    // An image tinygltf could not read (its file missing or refused) is an error when a material
    // uses it; the reason is kept for that message.
    images.problems.resize(model.images.size());
    images.decoded.resize(model.images.size());
    for (std::string& p : images.problems)
        if (p.empty() && !access.problem.empty()) p = access.problem;
    return importer(model, file, limits, budget, images).run();
}

result<animated_model> import_gltf(const std::filesystem::path& path, const gltf_limits& limits) {
    auto text = read_file(path, max_gltf_bytes, "glTF");
    if (!text) return text.err();
    return import_gltf_bytes(std::as_bytes(std::span(text->data(), text->size())), path.string(), path, limits);
}

}  // namespace pace
