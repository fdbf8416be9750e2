#include "pace/assets/gltf_export.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <sstream>

#include <tiny_gltf.h>

namespace pace {

namespace {

// Appends `data` to the one buffer as a view of its own (4-byte aligned) and an accessor over it.
class writer {
public:
    explicit writer(tinygltf::Model& m) : m_(m) { m_.buffers.emplace_back(); }

    template <class T>
    int add(const std::vector<T>& data, int type, int component, int target, bool minmax = false) {
        std::vector<unsigned char>& bytes = m_.buffers[0].data;
        while (bytes.size() % 4) bytes.push_back(0);
        tinygltf::BufferView v;
        v.buffer = 0;
        v.byteOffset = bytes.size();
        v.byteLength = data.size() * sizeof(T);
        v.target = target;
        const auto* from = reinterpret_cast<const unsigned char*>(data.data());
        bytes.insert(bytes.end(), from, from + v.byteLength);
        m_.bufferViews.push_back(v);
        tinygltf::Accessor a;
        a.bufferView = int(m_.bufferViews.size() - 1);
        a.byteOffset = 0;
        a.componentType = component;
        a.type = type;
        a.count = data.size() * sizeof(T) / (std::size_t(tinygltf::GetComponentSizeInBytes(std::uint32_t(component))) *
                                             std::size_t(tinygltf::GetNumComponentsInType(std::uint32_t(type))));
        if (minmax) {  // POSITION must say its bounds
            const auto* f = reinterpret_cast<const float*>(data.data());
            a.minValues.assign(3, 1e30), a.maxValues.assign(3, -1e30);
            for (std::size_t i = 0; i < a.count * 3; ++i)
                a.minValues[i % 3] = std::min(a.minValues[i % 3], double(f[i])), a.maxValues[i % 3] = std::max(a.maxValues[i % 3], double(f[i]));
        }
        m_.accessors.push_back(a);
        return int(m_.accessors.size() - 1);
    }

private:
    tinygltf::Model& m_;
};

std::vector<double> to_doubles(const float* f, std::size_t n) { return std::vector<double>(f, f + n); }

}  // namespace

result<std::vector<std::byte>> export_gltf(const animated_model& model, bool binary) {
    const mesh_data& mesh = model.mesh;
    if (mesh.positions.empty() || mesh.submeshes.empty())
        return make_error(log_code::invalid_argument, "export_gltf: mesh '" + mesh.name + "' has no geometry");
    const bool skinned = model.skeleton.joint_count() > 0;
    if (model.skeleton.fit != glm::mat4(1.0f))
        return make_error(log_code::invalid_argument, "export_gltf: mesh '" + mesh.name +
                                                          "' was fitted (fit_height); glTF has no place for the fit, export it before");
    if (skinned && (mesh.joints.size() != mesh.positions.size() || mesh.weights.size() != mesh.positions.size()))
        return make_error(log_code::invalid_argument, "export_gltf: a skeleton, but mesh '" + mesh.name + "' has no joints and weights");
    tinygltf::Model m;
    m.asset.version = "2.0";
    m.asset.generator = "Pace";
    writer w(m);
    const int positions = w.add(mesh.positions, TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER, true);
    const int normals = mesh.normals.size() == mesh.positions.size()
                            ? w.add(mesh.normals, TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER) : -1;
    int uvs = -1;
    if (mesh.uvs.size() == mesh.positions.size()) {
        std::vector<glm::vec2> flipped(mesh.uvs);
        for (glm::vec2& uv : flipped) uv.y = 1.0f - uv.y;  // glTF's v runs down the image
        uvs = w.add(flipped, TINYGLTF_TYPE_VEC2, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER);
    }
    // Each vertex's influences as exporters write them: heaviest first, and a joint of weight
    // zero as joint 0 (the glTF validator warns of any other, ACCESSOR_JOINTS_USED_ZERO_WEIGHT).
    // Tools that sort weights take the first as the heaviest: glTF-Transform's quantize moves a
    // leading zero's joint onto the weight it sorts there.
    std::vector<glm::u16vec4> joint_sets(mesh.joints);
    std::vector<glm::vec4> weight_sets(mesh.weights);
    for (std::size_t v = 0; v < joint_sets.size(); ++v) {
        std::array<std::pair<float, std::uint16_t>, 4> in;
        for (int k = 0; k < 4; ++k) in[std::size_t(k)] = {mesh.weights[v][k], mesh.weights[v][k] > 0.0f ? mesh.joints[v][k] : std::uint16_t(0)};
        std::stable_sort(in.begin(), in.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
        for (int k = 0; k < 4; ++k) weight_sets[v][k] = in[std::size_t(k)].first, joint_sets[v][k] = in[std::size_t(k)].second;
    }
    const int joints = skinned ? w.add(joint_sets, TINYGLTF_TYPE_VEC4, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TARGET_ARRAY_BUFFER) : -1;
    const int weights = skinned ? w.add(weight_sets, TINYGLTF_TYPE_VEC4, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER) : -1;
    tinygltf::Mesh gm;
    gm.name = mesh.name;
    for (const submesh_data& sm : mesh.submeshes) {
        tinygltf::Primitive p;
        p.mode = TINYGLTF_MODE_TRIANGLES;
        p.attributes["POSITION"] = positions;
        if (normals >= 0) p.attributes["NORMAL"] = normals;
        if (uvs >= 0) p.attributes["TEXCOORD_0"] = uvs;
        if (skinned) p.attributes["JOINTS_0"] = joints, p.attributes["WEIGHTS_0"] = weights;
        const std::vector<std::uint32_t> indices(mesh.indices.begin() + sm.first_index, mesh.indices.begin() + sm.first_index + sm.index_count);
        p.indices = w.add(indices, TINYGLTF_TYPE_SCALAR, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
        p.material = int(sm.material);
        gm.primitives.push_back(p);
    }
    m.meshes.push_back(gm);
    for (const material_data& md : mesh.materials) {
        tinygltf::Material mat;
        mat.name = md.name;
        mat.pbrMetallicRoughness.baseColorFactor = {md.diffuse.r, md.diffuse.g, md.diffuse.b, md.diffuse.a};
        mat.pbrMetallicRoughness.metallicFactor = 0.0;
        m.materials.push_back(mat);
    }
    tinygltf::Scene scene;
    // The mesh's node first, then the skeleton's nodes (in their order, parents first).
    tinygltf::Node mesh_node;
    mesh_node.name = mesh.name;
    mesh_node.mesh = 0;
    m.nodes.push_back(mesh_node);
    scene.nodes.push_back(0);
    if (skinned) {
        m.nodes[0].skin = 0;
        const skeleton& s = model.skeleton;
        for (std::size_t n = 0; n < s.nodes.size(); ++n) {
            tinygltf::Node node;
            node.name = s.nodes[n].name;
            const node_transform& r = s.nodes[n].rest;
            if (r.matrix) {
                node.matrix = to_doubles(glm::value_ptr(*r.matrix), 16);
            } else {
                node.translation = {r.translation.x, r.translation.y, r.translation.z};
                node.rotation = {r.rotation.x, r.rotation.y, r.rotation.z, r.rotation.w};
                node.scale = {r.scale.x, r.scale.y, r.scale.z};
            }
            m.nodes.push_back(node);
            if (s.nodes[n].parent < 0) scene.nodes.push_back(int(n + 1));
            else m.nodes[std::size_t(s.nodes[n].parent) + 1].children.push_back(int(n + 1));
        }
        tinygltf::Skin skin;
        for (std::uint32_t j : s.joint_nodes) skin.joints.push_back(int(j + 1));
        skin.inverseBindMatrices = w.add(s.inverse_bind, TINYGLTF_TYPE_MAT4, TINYGLTF_COMPONENT_TYPE_FLOAT, 0);
        m.skins.push_back(skin);
        for (const animation_clip& clip : model.clips) {
            tinygltf::Animation a;
            a.name = clip.name;
            for (const animation_channel& c : clip.channels) {
                if (c.path == channel_path::weights) continue;  // morph targets are not written
                tinygltf::AnimationSampler sm;
                sm.input = w.add(c.times, TINYGLTF_TYPE_SCALAR, TINYGLTF_COMPONENT_TYPE_FLOAT, 0);
                m.accessors[std::size_t(sm.input)].minValues = {c.times.front()};
                m.accessors[std::size_t(sm.input)].maxValues = {c.times.back()};
                if (c.path == channel_path::rotation) {
                    sm.output = w.add(c.values, TINYGLTF_TYPE_VEC4, TINYGLTF_COMPONENT_TYPE_FLOAT, 0);
                } else {
                    std::vector<glm::vec3> xyz;
                    for (const glm::vec4& v : c.values) xyz.emplace_back(v);
                    sm.output = w.add(xyz, TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT, 0);
                }
                sm.interpolation = c.interpolation == interpolation::step ? "STEP"
                                   : c.interpolation == interpolation::cubic_spline ? "CUBICSPLINE" : "LINEAR";
                a.samplers.push_back(sm);
                tinygltf::AnimationChannel ch;
                ch.sampler = int(a.samplers.size() - 1);
                ch.target_node = int(c.node + 1);
                ch.target_path = c.path == channel_path::translation ? "translation" : c.path == channel_path::rotation ? "rotation" : "scale";
                a.channels.push_back(ch);
            }
            m.animations.push_back(a);
        }
    }
    m.scenes.push_back(scene);
    m.defaultScene = 0;
    m.buffers[0].data.resize((m.buffers[0].data.size() + 3) & ~std::size_t(3));
    tinygltf::TinyGLTF saver;
    std::ostringstream out;
    if (!saver.WriteGltfSceneToStream(&m, out, !binary, binary))
        return make_error(log_code::invalid_argument, "export_gltf: tinygltf could not write mesh '" + mesh.name + "'");
    const std::string bytes = out.str();
    std::vector<std::byte> result(bytes.size());
    std::memcpy(result.data(), bytes.data(), bytes.size());
    return result;
}

}  // namespace pace
