// glTF as packers write it: KHR_mesh_quantization (integer attributes, the dequantization a
// node or the inverse bind matrices carry), EXT_meshopt_compression (decoded, its fallback
// buffer left without data), KHR_texture_transform; optional extensions Pace does not read are
// named in a warning, and a malformed compressed view is an error naming it.
#include <gtest/gtest.h>

#include <cstring>

#include <glm/gtc/matrix_transform.hpp>
#include <meshoptimizer.h>
#include <nlohmann/json.hpp>

#include "pace/assets/gltf_export.hpp"
#include "pace/assets/gltf_import.hpp"
#include "pace/base/log.hpp"
#include "../support/glb_bytes.hpp"
#include "../support/skinned_column.hpp"

namespace pace {
namespace {

using json = nlohmann::json;

// A .glb of `j` with `bin` as its BIN chunk (buffer 0), and more buffers as `j` lists them.
std::vector<std::byte> glb(json j, std::vector<unsigned char> bin) {
    while (bin.size() % 4) bin.push_back(0);
    if (!j.contains("buffers")) j["buffers"] = json::array();
    j["buffers"].insert(j["buffers"].begin(), json{{"byteLength", bin.size()}});
    return test::glb_bytes(j.dump(), std::as_bytes(std::span(bin)));
}

using test::append_bytes;

result<animated_model> import(const std::vector<std::byte>& bytes) { return import_gltf_bytes(bytes, "packed.glb"); }

// A quad of u16 positions on a 0..1000 grid (not normalized), placed by a node that scales by
// 1/1000 and moves by (1, 2, 3): the dequantizing transform gltfpack writes.
json quantized_quad() {
    return {{"asset", {{"version", "2.0"}}},
            {"extensionsUsed", {"KHR_mesh_quantization"}},
            {"extensionsRequired", {"KHR_mesh_quantization"}},
            {"bufferViews", json::array({{{"buffer", 0}, {"byteLength", 32}, {"byteStride", 8}},
                                         {{"buffer", 0}, {"byteOffset", 32}, {"byteLength", 16}, {"byteStride", 4}},
                                         {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 12}}})},
            {"accessors", json::array({{{"bufferView", 0}, {"componentType", 5123}, {"count", 4}, {"type", "VEC3"}},
                                       {{"bufferView", 1}, {"componentType", 5120}, {"normalized", true}, {"count", 4}, {"type", "VEC3"}},
                                       {{"bufferView", 2}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}}})},
            {"meshes", json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}, {"indices", 2}}})}}})},
            {"nodes", json::array({{{"mesh", 0}, {"translation", {1, 2, 3}}, {"scale", {0.001, 0.001, 0.001}}}})},
            {"scenes", json::array({{{"nodes", {0}}}})}};
}

std::vector<unsigned char> quantized_quad_bin() {
    std::vector<unsigned char> bin;
    append_bytes(bin, std::vector<std::uint16_t>{0, 0, 0, 0, 1000, 0, 0, 0, 1000, 1000, 0, 0, 0, 1000, 0, 0});  // xyz + pad
    append_bytes(bin, std::vector<std::int8_t>{0, 0, 127, 0, 0, 0, 127, 0, 0, 0, 127, 0, 0, 0, 127, 0});
    append_bytes(bin, std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3});
    return bin;
}

TEST(gltf_packed, quantized_positions_and_normals_are_placed_by_their_node) {
    auto r = import(glb(quantized_quad(), quantized_quad_bin()));
    ASSERT_TRUE(r.ok()) << r.err().message;
    ASSERT_EQ(r->mesh.positions.size(), 4u);
    EXPECT_NEAR(r->mesh.positions[0].x, 1.0f, 1e-6f);
    EXPECT_NEAR(r->mesh.positions[2].x, 2.0f, 1e-6f);
    EXPECT_NEAR(r->mesh.positions[2].y, 3.0f, 1e-6f);
    EXPECT_NEAR(r->mesh.positions[2].z, 3.0f, 1e-6f);
    EXPECT_NEAR(r->mesh.normals[1].z, 1.0f, 1e-6f);  // 127 normalized, renormalized after the node's scale
}

TEST(gltf_packed, a_texture_transform_places_quantized_texture_coordinates) {
    json j = quantized_quad();
    j["extensionsUsed"].push_back("KHR_texture_transform");
    j["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 60}, {"byteLength", 16}});
    j["accessors"].push_back({{"bufferView", 3}, {"componentType", 5123}, {"normalized", true}, {"count", 4}, {"type", "VEC2"}});
    j["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 3;
    j["meshes"][0]["primitives"][0]["material"] = 0;
    // The texture's image: a 1x1 PNG as a data URI.
    j["images"] = json::array({{{"uri",
                                 "data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8/5+hHgAHggJ/PchI7wAAAABJRU5ErkJggg=="}}});
    j["textures"] = json::array({{{"source", 0}}});
    j["materials"] = json::array({{{"pbrMetallicRoughness",
                                    {{"baseColorTexture",
                                      {{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"offset", {0.5, 0.25}}, {"scale", {2.0, 4.0}}}}}}}}}}}});
    std::vector<unsigned char> bin = quantized_quad_bin();
    append_bytes(bin, std::vector<std::uint16_t>{0, 0, 65535, 0, 65535, 65535, 0, 65535});
    auto r = import(glb(j, bin));
    ASSERT_TRUE(r.ok()) << r.err().message;
    ASSERT_EQ(r->mesh.uvs.size(), 4u);
    // (u, v) -> (0.5 + 2u, 0.25 + 4v), then v as Pace keeps it (1 - v).
    EXPECT_NEAR(r->mesh.uvs[0].x, 0.5f, 1e-5f);
    EXPECT_NEAR(r->mesh.uvs[0].y, 0.75f, 1e-5f);
    EXPECT_NEAR(r->mesh.uvs[2].x, 2.5f, 1e-5f);
    EXPECT_NEAR(r->mesh.uvs[2].y, 1.0f - 4.25f, 1e-5f);
    // A transform that asks for another set of coordinates is refused by name.
    j["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"]["KHR_texture_transform"]["texCoord"] = 1;
    auto other = import(glb(j, bin));
    ASSERT_FALSE(other.ok());
    EXPECT_NE(other.err().message.find("texCoord 1 (TEXCOORD_0 only is read)"), std::string::npos) << other.err().message;
}

// The quad's positions as floats, compressed by meshoptimizer into buffer 0, behind a view on
// buffer 1: a fallback the file leaves without data, as gltfpack -cc writes it.
json compressed_quad(std::vector<unsigned char>& bin) {
    const std::vector<float> positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    std::vector<unsigned char> packed(meshopt_encodeVertexBufferBound(4, 12));
    packed.resize(meshopt_encodeVertexBuffer(packed.data(), packed.size(), positions.data(), 4, 12));
    bin = packed;
    const std::size_t at = bin.size();
    append_bytes(bin, std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3});
    return {{"asset", {{"version", "2.0"}}},
            {"extensionsUsed", {"EXT_meshopt_compression"}},
            {"extensionsRequired", {"EXT_meshopt_compression"}},
            {"buffers", json::array({{{"byteLength", 48}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}}})},
            {"bufferViews", json::array({{{"buffer", 1}, {"byteLength", 48}, {"byteStride", 12},
                                          {"extensions", {{"EXT_meshopt_compression", {{"buffer", 0}, {"byteLength", packed.size()},
                                                                                      {"byteStride", 12}, {"count", 4}, {"mode", "ATTRIBUTES"}}}}}},
                                         {{"buffer", 0}, {"byteOffset", at}, {"byteLength", 12}}})},
            {"accessors", json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}},
                                       {{"bufferView", 1}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}}})},
            {"meshes", json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}})}}})},
            {"nodes", json::array({{{"mesh", 0}}})},
            {"scenes", json::array({{{"nodes", {0}}}})}};
}

TEST(gltf_packed, meshopt_compressed_views_are_decoded_and_their_fallback_needs_no_data) {
    std::vector<unsigned char> bin;
    const json j = compressed_quad(bin);
    auto r = import(glb(j, bin));
    ASSERT_TRUE(r.ok()) << r.err().message;
    ASSERT_EQ(r->mesh.positions.size(), 4u);
    EXPECT_EQ(r->mesh.positions[2], glm::vec3(1, 1, 0));
    EXPECT_EQ(r->mesh.positions[3], glm::vec3(0, 1, 0));
    // The same as a .gltf, its buffer a data URI: the fallback is rewritten there too.
    json t = j;
    std::string b64;
    {
        static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        std::vector<unsigned char> in = bin;
        for (std::size_t i = 0; i < in.size(); i += 3) {
            const std::uint32_t n = (std::uint32_t(in[i]) << 16) | (i + 1 < in.size() ? std::uint32_t(in[i + 1]) << 8 : 0) |
                                    (i + 2 < in.size() ? in[i + 2] : 0);
            b64 += digits[(n >> 18) & 63], b64 += digits[(n >> 12) & 63];
            b64 += i + 1 < in.size() ? digits[(n >> 6) & 63] : '=';
            b64 += i + 2 < in.size() ? digits[n & 63] : '=';
        }
    }
    t["buffers"].insert(t["buffers"].begin(), json{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + b64}});
    const std::string text = t.dump();
    auto r2 = import_gltf_bytes(std::as_bytes(std::span(text.data(), text.size())), "packed.gltf");
    ASSERT_TRUE(r2.ok()) << r2.err().message;
    EXPECT_EQ(r2->mesh.positions, r->mesh.positions);
}

TEST(gltf_packed, a_malformed_compressed_view_is_named_and_never_reaches_the_decoder) {
    struct bad {
        const char* key;
        json value;
        const char* says;
    };
    for (const bad& b : {bad{"byteStride", 16, "byteStride 16 differs from the view's 12"},
                         bad{"mode", "POINTS", "mode 'POINTS' (ATTRIBUTES, TRIANGLES or INDICES)"},
                         bad{"filter", "QUATERNION", "QUATERNION needs a byteStride of 8"},
                         bad{"count", 5, "do not fit the view's 48"},
                         bad{"byteLength", 1u << 20, "byteLength 1048576 is not a whole number from 0 to"},
                         bad{"buffer", 7, "buffer 7 is not a whole number from 0 to 1"}}) {
        std::vector<unsigned char> bin;
        json j = compressed_quad(bin);
        j["bufferViews"][0]["extensions"]["EXT_meshopt_compression"][b.key] = b.value;
        auto r = import(glb(j, bin));
        ASSERT_FALSE(r.ok()) << b.key;
        EXPECT_NE(r.err().message.find("buffer view 0 (EXT_meshopt_compression)"), std::string::npos) << r.err().message;
        EXPECT_NE(r.err().message.find(b.says), std::string::npos) << r.err().message;
    }
    // Bytes that are not a meshoptimizer stream.
    std::vector<unsigned char> bin;
    json j = compressed_quad(bin);
    for (std::size_t i = 0; i < 8; ++i) bin[i] = 0xff;
    auto r = import(glb(j, bin));
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.err().message.find("the compressed bytes do not decode"), std::string::npos) << r.err().message;
}

TEST(gltf_packed, an_optional_extension_pace_does_not_read_is_named_in_a_warning) {
    std::vector<std::string> warnings;
    set_logger([&](log_level level, log_code, std::string_view m) {
        if (level == log_level::warning) warnings.emplace_back(m);
    });
    json j = quantized_quad();
    j["extensionsUsed"].push_back("KHR_materials_sheen");
    auto r = import(glb(j, quantized_quad_bin()));
    set_logger({});
    ASSERT_TRUE(r.ok()) << r.err().message;
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("packed.glb: the extension KHR_materials_sheen is not read"), std::string::npos) << warnings[0];
}

TEST(gltf_packed, a_dequantization_folded_into_the_inverse_bind_matrices_is_taken_back_out) {
    // The column as a packer quantizes it: vertices in a unit box (D^-1 p), D folded into every
    // inverse bind matrix. Imported, its bind pose is the column's own and its poses too.
    const animated_model column = test::make_column();
    animated_model packed = column;
    const glm::mat4 d = glm::translate(glm::mat4(1.0f), glm::vec3(0.25f, -0.5f, 0.125f)) * glm::scale(glm::mat4(1.0f), glm::vec3(2.0f));
    const glm::mat4 d_inverse = glm::inverse(d);
    for (glm::vec3& p : packed.mesh.positions) p = glm::vec3(d_inverse * glm::vec4(p, 1.0f));
    for (glm::mat4& ibm : packed.skeleton.inverse_bind) ibm = ibm * d;
    auto bytes = export_gltf(packed, true);
    ASSERT_TRUE(bytes.ok()) << bytes.err().message;
    auto back = import_gltf_bytes(*bytes, "packed.glb");
    ASSERT_TRUE(back.ok()) << back.err().message;
    ASSERT_EQ(back->mesh.positions.size(), column.mesh.positions.size());
    for (std::size_t i = 0; i < column.mesh.positions.size(); ++i)
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(back->mesh.positions[i][c], column.mesh.positions[i][c], 1e-5f) << i;
    for (float t : {0.3f, 1.1f}) {
        const auto a = skin_positions(column.mesh, joint_matrices(column.skeleton, &column.clips[0], t));
        const auto b = skin_positions(back->mesh, joint_matrices(back->skeleton, &back->clips[0], t));
        for (std::size_t i = 0; i < a.size(); ++i)
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[i][c], b[i][c], 1e-5f) << i;
    }
}

}  // namespace
}  // namespace pace
