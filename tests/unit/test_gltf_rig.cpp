// Several meshes and skins in one file: every skin's joints in one skeleton (a node two skins
// share is two joints, each with its own inverse bind), unskinned meshes beside a character as
// rigid joints of their nodes, and a static file's node animation played through the same
// palette. Each vertex is checked posed, at rest and at the clip's end.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "pace/assets/animation_bake.hpp"
#include "pace/assets/gltf_import.hpp"
#include "../support/glb_bytes.hpp"

namespace pace {
namespace {

using json = nlohmann::json;

using test::append_bytes;

// One triangle (1,0,0), (0,0,0), (0,0,1), skinned to joint 0 with weight 1 (mesh 0) and bare
// (mesh 1); a clip of 1 s turning node "arm" 90 degrees about +z and moving node "cart" up 2.
// Nodes: 0 root [1, 3, 4, 5], 1 arm at (0,1,0) [2], 2 prop at (1,0,0) (mesh 1), 3 body (mesh 0,
// skin 0: arm, no inverse binds), 4 cart at (5,0,0) (mesh 1), 5 sleeve (mesh 0, skin 1: arm,
// inverse bind translate(0,-1,0)).
std::vector<std::byte> rig_file(bool with_skins = true) {
    std::vector<unsigned char> bin;
    append_bytes(bin, std::vector<float>{1, 0, 0, 0, 0, 0, 0, 0, 1});                         // 0: positions, 36
    append_bytes(bin, std::vector<std::uint8_t>{0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});           // 36: joints, 12
    append_bytes(bin, std::vector<float>{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0});                  // 48: weights, 48
    append_bytes(bin, std::vector<float>{0, 1});                                              // 96: times, 8
    const float h = std::sqrt(0.5f);
    append_bytes(bin, std::vector<float>{0, 0, 0, 1, 0, 0, h, h});                            // 104: rotations, 32
    append_bytes(bin, std::vector<float>{5, 0, 0, 5, 2, 0});                                  // 136: translations, 24
    append_bytes(bin, std::vector<float>{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1});   // 160: inverse bind, 64
    json j = {{"asset", {{"version", "2.0"}}},
              {"buffers", json::array({{{"byteLength", bin.size()}}})},
              {"bufferViews", json::array({{{"buffer", 0}, {"byteLength", 36}},
                                           {{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 12}},
                                           {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 48}},
                                           {{"buffer", 0}, {"byteOffset", 96}, {"byteLength", 8}},
                                           {{"buffer", 0}, {"byteOffset", 104}, {"byteLength", 32}},
                                           {{"buffer", 0}, {"byteOffset", 136}, {"byteLength", 24}},
                                           {{"buffer", 0}, {"byteOffset", 160}, {"byteLength", 64}}})},
              {"accessors", json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
                                         {{"bufferView", 1}, {"componentType", 5121}, {"count", 3}, {"type", "VEC4"}},
                                         {{"bufferView", 2}, {"componentType", 5126}, {"count", 3}, {"type", "VEC4"}},
                                         {{"bufferView", 3}, {"componentType", 5126}, {"count", 2}, {"type", "SCALAR"}, {"min", {0}}, {"max", {1}}},
                                         {{"bufferView", 4}, {"componentType", 5126}, {"count", 2}, {"type", "VEC4"}},
                                         {{"bufferView", 5}, {"componentType", 5126}, {"count", 2}, {"type", "VEC3"}},
                                         {{"bufferView", 6}, {"componentType", 5126}, {"count", 1}, {"type", "MAT4"}}})},
              {"meshes", json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0}, {"JOINTS_0", 1}, {"WEIGHTS_0", 2}}}}})}},
                                      {{"primitives", json::array({{{"attributes", {{"POSITION", 0}}}}})}}})},
              {"skins", json::array({{{"joints", {1}}}, {{"joints", {1}}, {"inverseBindMatrices", 6}}})},
              {"nodes", json::array({{{"name", "root"}, {"children", {1, 3, 4, 5}}},
                                     {{"name", "arm"}, {"translation", {0, 1, 0}}, {"children", {2}}},
                                     {{"name", "prop"}, {"translation", {1, 0, 0}}, {"mesh", 1}},
                                     {{"name", "body"}, {"mesh", 0}, {"skin", 0}},
                                     {{"name", "cart"}, {"translation", {5, 0, 0}}, {"mesh", 1}},
                                     {{"name", "sleeve"}, {"mesh", 0}, {"skin", 1}}})},
              {"animations", json::array({{{"name", "wave"},
                                           {"samplers", json::array({{{"input", 3}, {"output", 4}}, {{"input", 3}, {"output", 5}}})},
                                           {"channels", json::array({{{"sampler", 0}, {"target", {{"node", 1}, {"path", "rotation"}}}},
                                                                     {{"sampler", 1}, {"target", {{"node", 4}, {"path", "translation"}}}}})}}})},
              {"scenes", json::array({{{"nodes", {0}}}})}};
    if (!with_skins) {
        j.erase("skins");
        j["nodes"][3].erase("skin"), j["nodes"][3]["mesh"] = 1;
        j["nodes"][5].erase("skin"), j["nodes"][5]["mesh"] = 1;
    }
    while (bin.size() % 4) bin.push_back(0);
    return test::glb_bytes(j.dump(), std::as_bytes(std::span(bin)));
}

void expect_posed(glm::vec3 a, glm::vec3 b, const std::string& what) {
    EXPECT_NEAR(a.x, b.x, 1e-5f) << what;
    EXPECT_NEAR(a.y, b.y, 1e-5f) << what;
    EXPECT_NEAR(a.z, b.z, 1e-5f) << what;
}

TEST(GltfRig, SkinsAndRigidMeshesShareOneSkeleton) {
    auto model = import_gltf_bytes(rig_file(), "rig.glb");
    ASSERT_TRUE(model) << model.err().message;
    // Vertices in the nodes' order: prop (rigid), body (skin 0), cart (rigid), sleeve (skin 1).
    ASSERT_EQ(model->mesh.positions.size(), 12u);
    ASSERT_EQ(model->mesh.joints.size(), 12u);
    // Joints: skin 0's arm, skin 1's arm (the same node, its own inverse bind), then the rigid prop and cart.
    ASSERT_EQ(model->skeleton.joint_count(), 4u);
    EXPECT_EQ(model->skeleton.joint_nodes[0], model->skeleton.joint_nodes[1]);
    ASSERT_EQ(model->clips.size(), 1u);
    const animation_clip& wave = model->clips[0];
    const std::vector<glm::mat4> rest = joint_matrices(model->skeleton, nullptr, 0.0f);
    const std::vector<glm::mat4> end = joint_matrices(model->skeleton, &wave, 1.0f);
    const std::vector<glm::vec3> at_rest = skin_positions(model->mesh, rest);
    const std::vector<glm::vec3> posed = skin_positions(model->mesh, end);
    // The stored vertices are the rest pose: every joint matrix there is the identity.
    for (std::size_t i = 0; i < at_rest.size(); ++i) expect_posed(at_rest[i], model->mesh.positions[i], "rest vertex " + std::to_string(i));
    // The prop's corner (1,0,0) sits at arm (0,1,0) + prop (1,0,0) + (1,0,0) = (2,1,0) at rest;
    // with the arm turned 90 degrees: (0,1,0) + R(2,0,0) = (0,3,0).
    expect_posed(model->mesh.positions[0], {2, 1, 0}, "prop at rest");
    expect_posed(posed[0], {0, 3, 0}, "prop posed");
    // The body's (skin 0, bound where the arm stands): (1,0,0) -> (1,1,0) at rest, (0,2,0) posed.
    expect_posed(model->mesh.positions[3], {1, 1, 0}, "body at rest");
    expect_posed(posed[3], {0, 2, 0}, "body posed");
    // The cart moves up 2 with its own node's animation.
    expect_posed(model->mesh.positions[6], {6, 0, 0}, "cart at rest");
    expect_posed(posed[6], {6, 2, 0}, "cart posed");
    // The sleeve (skin 1, inverse bind translate(0,-1,0)): (1,0,0) -> (1,0,0) at rest, (1,2,0) posed.
    expect_posed(model->mesh.positions[9], {1, 0, 0}, "sleeve at rest");
    expect_posed(posed[9], {1, 2, 0}, "sleeve posed");
    // The prop hangs below a joint: an attachment, its material apart and marked; the cart is not.
    ASSERT_EQ(model->mesh.materials.size(), 2u);
    ASSERT_GE(model->mesh.submeshes.size(), 2u);
    const material_data& prop = model->mesh.materials[model->mesh.submeshes[0].material];
    const material_data& body = model->mesh.materials[model->mesh.submeshes[1].material];
    EXPECT_TRUE(prop.attachment);
    EXPECT_EQ(prop.name, "default (attachment)");
    EXPECT_FALSE(body.attachment);
}

// Without skins, the clip that moves mesh nodes still plays: the file is rigged by its animation.
TEST(GltfRig, NodeAnimationOfAStaticFileIsPlayed) {
    auto model = import_gltf_bytes(rig_file(false), "props.glb");
    ASSERT_TRUE(model) << model.err().message;
    // The prop (under the turning arm) and the cart are rigid joints; body and sleeve, which
    // nothing moves, share the still joint.
    ASSERT_EQ(model->skeleton.joint_count(), 3u);
    ASSERT_EQ(model->clips.size(), 1u);
    const std::vector<glm::vec3> posed = skin_positions(model->mesh, joint_matrices(model->skeleton, &model->clips[0], 1.0f));
    expect_posed(posed[0], {0, 3, 0}, "prop posed");
    expect_posed(posed[6], {6, 2, 0}, "cart posed");
    expect_posed(posed[3], {1, 0, 0}, "body (now rigid under the root) stands still");
}

// Morph targets: a triangle with two targets (vertex 2 up by 1; vertex 0 left by 1), rest
// weights (0.5, 0), and a clip animating both weights 0 -> 1 over a second. The vertices hold the
// rest weights; a pose adds weight - rest of each target's deltas, on the CPU and in the palette.
std::vector<std::byte> morph_file() {
    std::vector<unsigned char> bin;
    append_bytes(bin, std::vector<float>{1, 0, 0, 0, 0, 0, 0, 0, 1});   // 0: positions, 36
    append_bytes(bin, std::vector<float>{0, 0, 0, 0, 0, 0, 0, 1, 0});   // 36: target 0, 36
    append_bytes(bin, std::vector<float>{-1, 0, 0, 0, 0, 0, 0, 0, 0});  // 72: target 1, 36
    append_bytes(bin, std::vector<float>{0, 1});                        // 108: times, 8
    append_bytes(bin, std::vector<float>{0, 0, 1, 1});                  // 116: weights, 16
    json j = {{"asset", {{"version", "2.0"}}},
              {"buffers", json::array({{{"byteLength", bin.size()}}})},
              {"bufferViews", json::array({{{"buffer", 0}, {"byteLength", 36}},
                                           {{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 36}},
                                           {{"buffer", 0}, {"byteOffset", 72}, {"byteLength", 36}},
                                           {{"buffer", 0}, {"byteOffset", 108}, {"byteLength", 8}},
                                           {{"buffer", 0}, {"byteOffset", 116}, {"byteLength", 16}}})},
              {"accessors", json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
                                         {{"bufferView", 1}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
                                         {{"bufferView", 2}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
                                         {{"bufferView", 3}, {"componentType", 5126}, {"count", 2}, {"type", "SCALAR"}, {"min", {0}}, {"max", {1}}},
                                         {{"bufferView", 4}, {"componentType", 5126}, {"count", 4}, {"type", "SCALAR"}}})},
              {"meshes", json::array({{{"weights", {0.5, 0.0}},
                                       {"primitives", json::array({{{"attributes", {{"POSITION", 0}}},
                                                                     {"targets", json::array({{{"POSITION", 1}}, {{"POSITION", 2}}})}}})}}})},
              {"nodes", json::array({{{"name", "face"}, {"mesh", 0}}})},
              {"animations", json::array({{{"name", "blink"},
                                           {"samplers", json::array({{{"input", 3}, {"output", 4}}})},
                                           {"channels", json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}})}}})},
              {"scenes", json::array({{{"nodes", {0}}}})}};
    while (bin.size() % 4) bin.push_back(0);
    return test::glb_bytes(j.dump(), std::as_bytes(std::span(bin)));
}

TEST(GltfRig, MorphTargetsAreReadAndTheirWeightsBaked) {
    auto model = import_gltf_bytes(morph_file(), "morph.glb");
    ASSERT_TRUE(model) << model.err().message;
    ASSERT_EQ(model->mesh.morph_targets.size(), 2u);
    EXPECT_EQ(model->skeleton.morph_rest, (std::vector<float>{0.5f, 0.0f}));
    expect_posed(model->mesh.positions[2], {0, 0.5f, 1}, "vertex 2 holds the rest weight");
    ASSERT_EQ(model->clips.size(), 1u);
    const animation_clip& blink = model->clips[0];
    const auto joints = joint_matrices(model->skeleton, &blink, 1.0f);
    const std::vector<float> end = morph_weights(model->skeleton, &blink, 1.0f);
    EXPECT_EQ(end, (std::vector<float>{0.5f, 1.0f}));  // less the rest
    const std::vector<glm::vec3> posed = skin_positions(model->mesh, joints, end);
    expect_posed(posed[2], {0, 1, 1}, "vertex 2 at weight 1");
    expect_posed(posed[0], {0, 0, 0}, "vertex 0 at weight 1");
    const std::vector<glm::vec3> start = skin_positions(model->mesh, joint_matrices(model->skeleton, &blink, 0.0f),
                                                        morph_weights(model->skeleton, &blink, 0.0f));
    expect_posed(start[2], {0, 0, 1}, "vertex 2 at weight 0");
    // The palette holds the same weights after the joints, frame by frame.
    auto palette = bake_palette(model->skeleton, model->clips, {.rate = 10.0f});
    ASSERT_TRUE(palette) << palette.err().message;
    ASSERT_EQ(palette->morph_targets, 2u);
    const std::vector<float> half = palette->morphs(0, 5);  // t = 0.5
    EXPECT_NEAR(half[0], 0.0f, 1e-6f);                        // 0.5 - 0.5
    EXPECT_NEAR(half[1], 0.5f, 1e-6f);
    // The deltas texture: (targets, first weight texel) then each vertex's deltas.
    auto deltas = bake_morph_deltas(model->mesh, model->skeleton.joint_count());
    ASSERT_TRUE(deltas) << deltas.err().message;
    EXPECT_EQ(deltas->texels[0], glm::vec4(2.0f, float(3 * model->skeleton.joint_count()), 0.0f, 0.0f));
    EXPECT_EQ(deltas->texels[1 + 2 * (2 * 2 + 0)], glm::vec4(0, 1, 0, 0));  // vertex 2, target 0
    EXPECT_EQ(deltas->texels[1 + 2 * (0 * 2 + 1)], glm::vec4(-1, 0, 0, 0));  // vertex 0, target 1
}

// Without a clip for the weights, the rest weights are applied and the targets dropped.
TEST(GltfRig, StillMorphTargetsAreApplied) {
    std::vector<std::byte> bytes = morph_file();
    // The same file without its animation: the JSON chunk rewritten.
    const std::uint32_t json_length = std::uint32_t(bytes[12]) | std::uint32_t(bytes[13]) << 8 | std::uint32_t(bytes[14]) << 16 | std::uint32_t(bytes[15]) << 24;
    json j = json::parse(std::string(reinterpret_cast<const char*>(bytes.data() + 20), json_length));
    j.erase("animations");
    std::vector<unsigned char> bin(reinterpret_cast<const unsigned char*>(bytes.data() + 20 + json_length + 8),
                                   reinterpret_cast<const unsigned char*>(bytes.data() + bytes.size()));
    auto model = import_gltf_bytes(test::glb_bytes(j.dump(), std::as_bytes(std::span(bin))), "still.glb");
    ASSERT_TRUE(model) << model.err().message;
    EXPECT_TRUE(model->mesh.morph_targets.empty());
    EXPECT_EQ(model->skeleton.joint_count(), 0u);
    expect_posed(model->mesh.positions[2], {0, 0.5f, 1}, "the rest weight applied");
}

}  // namespace
}  // namespace pace
