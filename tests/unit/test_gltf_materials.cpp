// glTF materials as the metallic-roughness programs read them: every factor and texture slot,
// KHR_materials_emissive_strength, alpha modes and sides; tangents from the file or generated
// (MikkTSpace's construction, mirrored seams split); a malformed material named.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "pace/assets/gltf_import.hpp"
#include "pace/assets/mesh_tangents.hpp"
#include "pace/base/image.hpp"
#include "test_helpers.hpp"

namespace pace {
namespace {

using json = nlohmann::json;

// A 2x2 PNG of one colour.
void write_solid_png(const std::filesystem::path& path, rgba8 c) {
    image_rgba8 image{2, 2, std::vector<std::uint8_t>(16)};
    for (std::size_t i = 0; i < 16; i += 4) image.pixels[i] = c.r, image.pixels[i + 1] = c.g, image.pixels[i + 2] = c.b, image.pixels[i + 3] = c.a;
    ASSERT_TRUE(write_png(image, path));
}

// A unit quad in z = 0 facing +z (glTF texture coordinates: v down), with `extra` merged in,
// beside five PNGs of distinct colours.
std::filesystem::path write_quad(const test::temp_dir& dir, const json& material, bool tangents = false) {
    const char* names[5] = {"base.png", "mr.png", "normal.png", "occlusion.png", "emissive.png"};
    const rgba8 colours[5] = {{200, 100, 50, 255}, {0, 128, 255, 255}, {128, 128, 255, 255}, {64, 0, 0, 255}, {255, 255, 0, 255}};
    for (int i = 0; i < 5; ++i) write_solid_png(dir.path / names[i], colours[i]);
    const float positions[12] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    const float normals[12] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    const float uvs[8] = {0, 1, 1, 1, 1, 0, 0, 0};
    const float tangent_values[16] = {0, 1, 0, -1, 0, 1, 0, -1, 0, 1, 0, -1, 0, 1, 0, -1};
    const std::uint16_t indices[6] = {0, 1, 2, 0, 2, 3};
    std::string bin(reinterpret_cast<const char*>(positions), 48);
    bin.append(reinterpret_cast<const char*>(normals), 48);
    bin.append(reinterpret_cast<const char*>(uvs), 32);
    bin.append(reinterpret_cast<const char*>(tangent_values), 64);
    bin.append(reinterpret_cast<const char*>(indices), 12);
    dir.write("quad.bin", bin);
    json attributes = {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}};
    if (tangents) attributes["TANGENT"] = 3;
    json j = {{"asset", {{"version", "2.0"}}},
              {"buffers", json::array({{{"uri", "quad.bin"}, {"byteLength", bin.size()}}})},
              {"bufferViews", json::array({{{"buffer", 0}, {"byteLength", 48}},
                                           {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 48}},
                                           {{"buffer", 0}, {"byteOffset", 96}, {"byteLength", 32}},
                                           {{"buffer", 0}, {"byteOffset", 128}, {"byteLength", 64}},
                                           {{"buffer", 0}, {"byteOffset", 192}, {"byteLength", 12}}})},
              {"accessors", json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"},
                                          {"min", {0, 0, 0}}, {"max", {1, 1, 0}}},
                                         {{"bufferView", 1}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}},
                                         {{"bufferView", 2}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}},
                                         {{"bufferView", 3}, {"componentType", 5126}, {"count", 4}, {"type", "VEC4"}},
                                         {{"bufferView", 4}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}}})},
              {"images", json::array()},
              {"textures", json::array()},
              {"materials", json::array({material})},
              {"meshes", json::array({{{"primitives", json::array({{{"attributes", attributes}, {"indices", 4}, {"material", 0}}})}}})},
              {"nodes", json::array({{{"mesh", 0}}})},
              {"scenes", json::array({{{"nodes", {0}}}})}};
    for (int i = 0; i < 5; ++i) {
        j["images"].push_back({{"uri", names[i]}});
        j["textures"].push_back({{"source", i}});
    }
    if (material.contains("extensions")) j["extensionsUsed"] = {"KHR_materials_emissive_strength"};
    return dir.write("quad.gltf", j.dump());
}

json full_material() {
    return {{"name", "everything"},
            {"pbrMetallicRoughness",
             {{"baseColorFactor", {0.5, 0.6, 0.7, 0.8}},
              {"baseColorTexture", {{"index", 0}}},
              {"metallicFactor", 0.25},
              {"roughnessFactor", 0.75},
              {"metallicRoughnessTexture", {{"index", 1}}}}},
            {"normalTexture", {{"index", 2}, {"scale", 0.5}}},
            {"occlusionTexture", {{"index", 3}, {"strength", 0.3}}},
            {"emissiveTexture", {{"index", 4}}},
            {"emissiveFactor", {1.0, 0.5, 0.25}},
            {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4.0}}}}},
            {"alphaMode", "MASK"},
            {"alphaCutoff", 0.3},
            {"doubleSided", true}};
}

TEST(GltfMaterials, EveryFactorAndTextureSlotIsRead) {
    test::temp_dir dir;
    auto model = import_gltf(write_quad(dir, full_material()));
    ASSERT_TRUE(model) << model.err().message;
    ASSERT_EQ(model->mesh.materials.size(), 1u);
    const material_data& md = model->mesh.materials[0];
    EXPECT_TRUE(md.metallic_roughness);
    EXPECT_EQ(md.diffuse, glm::vec4(0.5f, 0.6f, 0.7f, 0.8f));
    EXPECT_FLOAT_EQ(md.metallic, 0.25f);
    EXPECT_FLOAT_EQ(md.roughness, 0.75f);
    EXPECT_FLOAT_EQ(md.normal_scale, 0.5f);
    EXPECT_FLOAT_EQ(md.occlusion_strength, 0.3f);
    EXPECT_EQ(md.emissive, glm::vec3(4.0f, 2.0f, 1.0f));  // the factor times the strength
    EXPECT_EQ(md.alpha_mode, alpha_mode::mask);
    EXPECT_FLOAT_EQ(md.alpha_cutoff, 0.3f);
    EXPECT_TRUE(md.double_sided);
    // Each slot holds its own image.
    ASSERT_TRUE(md.diffuse_image && md.metallic_roughness_image && md.normal_image && md.occlusion_image && md.emissive_image);
    EXPECT_EQ(md.diffuse_image->at(0, 0).r, 200);
    EXPECT_EQ(md.metallic_roughness_image->at(0, 0).g, 128);
    EXPECT_EQ(md.normal_image->at(0, 0).b, 255);
    EXPECT_EQ(md.occlusion_image->at(0, 0).r, 64);
    EXPECT_EQ(md.emissive_image->at(0, 0).g, 255);
    // A normal texture gets tangents: generated here, along +u (+x), the bitangent along +v (+y).
    ASSERT_EQ(model->mesh.tangents.size(), model->mesh.positions.size());
    for (const glm::vec4& t : model->mesh.tangents) {
        EXPECT_NEAR(t.x, 1.0f, 1e-6f);
        EXPECT_NEAR(t.y, 0.0f, 1e-6f);
        EXPECT_EQ(t.w, 1.0f);
    }
}

TEST(GltfMaterials, DefaultsAndOpaqueAlpha) {
    test::temp_dir dir;
    auto model = import_gltf(write_quad(dir, {{"pbrMetallicRoughness", {{"baseColorFactor", {1.0, 1.0, 1.0, 0.25}}}}}));
    ASSERT_TRUE(model) << model.err().message;
    const material_data& md = model->mesh.materials[0];
    EXPECT_EQ(md.alpha_mode, alpha_mode::opaque);
    EXPECT_EQ(md.diffuse.a, 1.0f);  // OPAQUE ignores the factor's alpha
    EXPECT_FLOAT_EQ(md.metallic, 1.0f);  // glTF's defaults
    EXPECT_FLOAT_EQ(md.roughness, 1.0f);
    EXPECT_FALSE(md.double_sided);
    EXPECT_EQ(md.emissive, glm::vec3(0.0f));
    EXPECT_TRUE(model->mesh.tangents.empty());  // no normal texture, no tangents
}

TEST(GltfMaterials, TheFilesTangentsAreKept) {
    test::temp_dir dir;
    auto model = import_gltf(write_quad(dir, {{"normalTexture", {{"index", 2}}}}, true));
    ASSERT_TRUE(model) << model.err().message;
    ASSERT_EQ(model->mesh.tangents.size(), 4u);
    for (const glm::vec4& t : model->mesh.tangents) EXPECT_EQ(t, glm::vec4(0, 1, 0, -1));
}

TEST(GltfMaterials, MalformedMaterialsAreNamed) {
    struct bad {
        json material;
        const char* says;
    };
    const bad cases[] = {
        {{{"alphaMode", "SOMETIMES"}}, "material 0: alphaMode \"SOMETIMES\" (OPAQUE, MASK or BLEND)"},
        {{{"alphaMode", "MASK"}, {"alphaCutoff", -1}}, "material 0: alphaCutoff is not a number of 0 or more"},
        {{{"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", -2}}}}}},
         "material 0: KHR_materials_emissive_strength: emissiveStrength is not a number of 0 or more"},
        {{{"normalTexture", {{"index", 9}}}}, "material 0 normalTexture: texture 9 does not exist"},
        {{{"emissiveFactor", {1, 1}}}, "emissiveFactor"},  // tinygltf says it first: "must be 3, but got 2"
    };
    for (const bad& b : cases) {
        test::temp_dir dir;
        auto model = import_gltf(write_quad(dir, b.material));
        ASSERT_FALSE(model) << b.says;
        EXPECT_NE(model.err().message.find(b.says), std::string::npos) << model.err().message;
        EXPECT_NE(model.err().message.find("quad.gltf"), std::string::npos) << model.err().message;
    }
}

// Two triangles sharing an edge, the second's texture coordinates mirrored across it: the
// shared vertices are split, and each half keeps its own frame.
TEST(MeshTangents, AMirroredSeamIsSplit) {
    mesh_data m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}, {2, 1, 0}};
    m.normals.assign(6, {0, 0, 1});
    // Left square: u along +x; right square: u back along +x mirrored (u = 2 - x).
    m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}, {0, 1}};
    m.indices = {0, 1, 2, 0, 2, 3, 1, 4, 5, 1, 5, 2};
    fill_tangents(m);
    ASSERT_EQ(m.tangents.size(), m.positions.size());
    EXPECT_EQ(m.positions.size(), 8u);  // vertices 1 and 2 shared by both windings: copied
    for (std::size_t t = 0; t < 4; ++t) {
        const float w = t < 2 ? 1.0f : -1.0f;
        for (int k = 0; k < 3; ++k) {
            const glm::vec4 tangent = m.tangents[m.indices[3 * t + std::size_t(k)]];
            EXPECT_EQ(tangent.w, w) << "triangle " << t;
            EXPECT_NEAR(tangent.x, t < 2 ? 1.0f : -1.0f, 1e-6f) << "triangle " << t;  // along increasing u
        }
    }
}

// On a curved surface each tangent lies in its vertex's tangent plane, unit length.
TEST(MeshTangents, PerpendicularToTheNormal) {
    mesh_data m;
    for (int i = 0; i <= 8; ++i)
        for (int j = 0; j <= 8; ++j) {
            const float a = float(i) / 8.0f * 3.0f, y = float(j) / 8.0f;
            m.positions.push_back({std::cos(a), y, std::sin(a)});
            m.normals.push_back({std::cos(a), 0, std::sin(a)});
            m.uvs.push_back({float(i) / 8.0f, y});
        }
    for (std::uint32_t i = 0; i < 8; ++i)
        for (std::uint32_t j = 0; j < 8; ++j) {
            const std::uint32_t a = i * 9 + j, b = a + 9;
            m.indices.insert(m.indices.end(), {a, a + 1, b, b, a + 1, b + 1});
        }
    fill_tangents(m);
    ASSERT_EQ(m.tangents.size(), m.positions.size());
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
        const glm::vec3 t(m.tangents[v]);
        EXPECT_NEAR(glm::length(t), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(t, m.normals[v]), 0.0f, 1e-5f);
        // u runs with the angle: the tangent is the circle's direction, (-sin a, 0, cos a).
        const float a = float(v / 9) / 8.0f * 3.0f;
        EXPECT_NEAR(t.x, -std::sin(a), 1e-4f);
        EXPECT_NEAR(t.z, std::cos(a), 1e-4f);
    }
}

}  // namespace
}  // namespace pace
