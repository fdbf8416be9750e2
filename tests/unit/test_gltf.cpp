// glTF import and export: the walker and the column round trip; the committed walker.gltf is
// what pace-character writes; every malformed file is an error naming the file and the element.
#include <gtest/gtest.h>

#include <filesystem>
#include <cstring>
#include <fstream>

#include <nlohmann/json.hpp>

#include "pace/base/file_io.hpp"
#include "pace/assets/gltf_export.hpp"
#include "pace/assets/gltf_import.hpp"
#include "pace/base/image.hpp"
#include "pace/scenes/figure.hpp"
#include "../support/glb_bytes.hpp"
#include "../support/skinned_column.hpp"

namespace pace {
namespace {

std::string as_text(const std::vector<std::byte>& b) { return std::string(reinterpret_cast<const char*>(b.data()), b.size()); }

result<animated_model> import_text(const std::string& text, const std::filesystem::path& path = {}) {
    return import_gltf_bytes(std::as_bytes(std::span(text.data(), text.size())), "column.gltf", path);
}

// The column as glTF JSON, to be broken one element at a time.
nlohmann::json column_json(const animated_model& m = test::make_column()) {
    auto bytes = export_gltf(m, false);
    EXPECT_TRUE(bytes.ok());
    return nlohmann::json::parse(as_text(*bytes));
}

void expect_error(const result<animated_model>& r, const std::string& part) {
    ASSERT_FALSE(r.ok()) << "imported, but should fail with: " << part;
    EXPECT_NE(r.err().message.find("column.gltf"), std::string::npos) << r.err().message;
    EXPECT_NE(r.err().message.find(part), std::string::npos) << r.err().message;
}

TEST(gltf_import, the_column_round_trips_with_its_skin_and_clips) {
    const animated_model column = test::make_column();
    for (bool binary : {false, true}) {
        auto bytes = export_gltf(column, binary);
        ASSERT_TRUE(bytes.ok());
        auto back = import_gltf_bytes(*bytes, "column.gltf");
        ASSERT_TRUE(back.ok()) << back.err().message;
        EXPECT_EQ(back->mesh.positions, column.mesh.positions);
        EXPECT_EQ(back->mesh.joints, column.mesh.joints);
        EXPECT_EQ(back->mesh.indices, column.mesh.indices);
        ASSERT_EQ(back->skeleton.joint_count(), 2u);
        ASSERT_EQ(back->clips.size(), 4u);
        EXPECT_EQ(back->clips[3].name, "lean");
        EXPECT_FLOAT_EQ(back->clips[0].duration, 2.0f);
        // The pose the imported skeleton gives is the generated one's.
        for (float t : {0.0f, 0.4f, 1.0f, 1.7f}) {
            const auto a = joint_matrices(column.skeleton, &column.clips[0], t);
            const auto b = joint_matrices(back->skeleton, &back->clips[0], t);
            for (int j = 0; j < 2; ++j)
                for (int c = 0; c < 4; ++c)
                    for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[j][c][r], b[j][c][r], 1e-6f);
        }
    }
}

TEST(gltf_import, the_bent_column_s_tip_is_where_the_rotation_puts_it) {
    const animated_model column = test::make_column();
    const std::vector<glm::vec3> posed = skin_positions(column.mesh, joint_matrices(column.skeleton, &column.clips[0], 1.0f));
    // The tip ring (vertices 8..11) turned 90 degrees about (0, 1, 0): x = -1, y = 1 +- 0.15.
    for (int i = 8; i < 12; ++i) {
        EXPECT_NEAR(posed[std::size_t(i)].x, -1.0f, 1e-5f);
        EXPECT_NEAR(std::fabs(posed[std::size_t(i)].y - 1.0f), 0.15f, 1e-5f);
    }
    EXPECT_EQ(posed[0], column.mesh.positions[0]);  // the base stays
}

TEST(gltf_import, the_committed_walker_is_what_pace_character_writes) {
    auto committed = read_file(std::filesystem::path(PACE_SOURCE_DIR) / "assets/models/walker.gltf", max_gltf_bytes, "glTF");
    ASSERT_TRUE(committed.ok()) << committed.err().message;
    auto now = export_gltf(pacemark::make_walker(), false);
    ASSERT_TRUE(now.ok());
    EXPECT_TRUE(*committed == as_text(*now)) << "assets/models/walker.gltf is stale: run build/bin/pace-character assets/models/walker.gltf";
    auto walker = import_gltf(std::filesystem::path(PACE_SOURCE_DIR) / "assets/models/walker.gltf");
    ASSERT_TRUE(walker.ok()) << walker.err().message;
    EXPECT_EQ(walker->skeleton.joint_count(), 11u);
    EXPECT_TRUE(walker->find_clip("walk").has_value());
    EXPECT_TRUE(walker->find_clip("idle").has_value());
    EXPECT_EQ(walker->mesh.submeshes.size(), 3u);
}

TEST(gltf_import, an_accessor_past_its_buffer_view_is_named) {
    nlohmann::json j = column_json();
    j["accessors"][0]["count"] = 100000;
    expect_error(import_text(j.dump()), "accessor 0 (mesh 0 'column' primitive 0 POSITION)");
}

// An offset near 2^64 wrapped the end check back inside the view and the read went wild.
TEST(gltf_import, an_accessor_offset_that_would_wrap_is_refused) {
    nlohmann::json j = column_json();
    j["accessors"][0]["byteOffset"] = std::uint64_t(-1) - (std::uint64_t(1) << 30) + 1;
    expect_error(import_text(j.dump()), "accessor 0 (mesh 0 'column' primitive 0 POSITION): its");
    j = column_json();
    j["bufferViews"][0]["byteStride"] = 4096;  // the span's other factor, bounded by the reader
    expect_error(import_text(j.dump()), "byteStride");
}

TEST(gltf_import, a_joint_past_the_skin_is_named) {
    animated_model m = test::make_column();
    m.mesh.joints[5] = {7, 0, 0, 0};
    expect_error(import_text(column_json(m).dump()), "vertex 5 names joint 7; the skin has 2");
}

TEST(gltf_import, weights_that_do_not_sum_to_one_are_named) {
    animated_model m = test::make_column();
    m.mesh.weights[3] = {0.5f, 0.0f, 0.0f, 0.0f};
    expect_error(import_text(column_json(m).dump()), "vertex 3's weights sum to 0.5");
}

TEST(gltf_import, a_missing_buffer_is_named) {
    nlohmann::json j = column_json();
    j["bufferViews"][2]["buffer"] = 7;
    const auto r = import_text(j.dump());
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.err().message.find("column.gltf"), std::string::npos) << r.err().message;
    EXPECT_NE(r.err().message.find("buffer"), std::string::npos) << r.err().message;
}

TEST(gltf_import, a_node_cycle_is_refused) {
    nlohmann::json j = column_json();
    j["scenes"][0]["nodes"] = {0};
    j["nodes"][2]["children"] = {1};  // base -> tip -> base
    expect_error(import_text(j.dump()), "cycle");
}

TEST(gltf_import, a_node_with_two_parents_is_refused) {
    nlohmann::json j = column_json();
    j["nodes"][0]["children"] = {2};  // the tip is the base's child already
    expect_error(import_text(j.dump()), "node 2 has more than one parent");
}

TEST(gltf_import, an_unknown_interpolation_is_named) {
    nlohmann::json j = column_json();
    j["animations"][1]["samplers"][0]["interpolation"] = "SMOOTH";
    expect_error(import_text(j.dump()), "animation 1 channel 0: interpolation 'SMOOTH'");
}

TEST(gltf_import, keys_out_of_order_are_named) {
    animated_model m = test::make_column();
    m.clips[2].channels[0].times = {0.0f, 1.5f, 1.0f};
    expect_error(import_text(column_json(m).dump()), "animation 2 channel 0 input: key 2's time 1.000000 is not after the one before");
}

TEST(gltf_import, json_nested_too_deep_is_refused_before_parsing) {
    std::string deep;
    for (int i = 0; i < 10000; ++i) deep += "[";
    expect_error(import_text(deep), "JSON nested more than 64 deep");
}

TEST(gltf_import, not_gltf_and_a_short_glb_are_errors) {
    expect_error(import_text("not a glTF file"), "column.gltf: ");
    expect_error(import_text(std::string("glTF\x02\0\0\0", 8)), "a GLB of 8 bytes, shorter than its headers");
}

TEST(gltf_import, external_files_are_read_beside_the_file_only) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "pace_gltf_test";
    std::filesystem::create_directories(dir / "inner");
    nlohmann::json j = column_json();
    // The buffer moved out into a file beside the glTF: it loads.
    auto bytes = export_gltf(test::make_column(), true);
    ASSERT_TRUE(bytes.ok());
    // A .glb's binary chunk is the buffer: write it out as column.bin.
    std::uint32_t json_length = 0;
    std::memcpy(&json_length, bytes->data() + 12, 4);
    const std::size_t bin_at = 20 + json_length + 8;
    {
        std::ofstream bin(dir / "inner/column.bin", std::ios::binary);
        bin.write(reinterpret_cast<const char*>(bytes->data() + bin_at), std::streamsize(bytes->size() - bin_at));
    }
    j["buffers"][0]["uri"] = "column.bin";
    const std::filesystem::path gltf = dir / "inner/column.gltf";
    auto ok = import_text(j.dump(), gltf);
    EXPECT_TRUE(ok.ok()) << ok.err().message;
    // Out of the folder, or with no folder at all: refused, naming the path.
    j["buffers"][0]["uri"] = "../column.bin";
    std::filesystem::copy_file(dir / "inner/column.bin", dir / "column.bin", std::filesystem::copy_options::overwrite_existing);
    expect_error(import_text(j.dump(), gltf), "../column.bin");
    j["buffers"][0]["uri"] = "column.bin";
    expect_error(import_text(j.dump()), "external file 'column.bin' of a glTF given as bytes");
    std::filesystem::remove_all(dir);
}

TEST(gltf_import, a_textured_material_carries_its_decoded_image) {
    // A 2x2 PNG (red, green over blue, white) as the base colour texture of the column's material.
    nlohmann::json j = column_json();
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "pace_gltf_texture";
    std::filesystem::create_directories(dir);
    image_rgba8 img{2, 2, {0, 0, 255, 255, 255, 255, 255, 255, 255, 0, 0, 255, 0, 255, 0, 255}};  // rows bottom first
    ASSERT_TRUE(write_png(img, dir / "checker.png").ok());
    j["images"] = {{{"uri", "checker.png"}}};
    j["textures"] = {{{"source", 0}}};
    j["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
    auto m = import_text(j.dump(), dir / "column.gltf");
    ASSERT_TRUE(m.ok()) << m.err().message;
    ASSERT_TRUE(m->mesh.materials[0].diffuse_image);
    EXPECT_EQ(m->mesh.materials[0].diffuse_image->width, 2u);
    EXPECT_EQ(m->mesh.materials[0].diffuse_image->pixels, img.pixels);  // kept bottom row first, as Pace keeps images
    j["textures"][0]["source"] = 4;
    expect_error(import_text(j.dump(), dir / "column.gltf"), "");
    std::filesystem::remove_all(dir);
}

// Budgets and what the specification says a loader MUST do, on small files built here: a GLB of
// `j` with `bin` as its BIN chunk (the buffer without a uri).
namespace budgets {

std::vector<std::byte> glb(nlohmann::json j, std::vector<float> bin, std::uint32_t version = 2, std::int64_t bin_extra = 0) {
    j["buffers"] = nlohmann::json::array({{{"byteLength", bin.size() * 4}}});
    return test::glb_bytes(j.dump(), std::as_bytes(std::span(bin)), version, bin_extra);
}

// One triangle placed by each of `nodes` nodes, one material.
nlohmann::json triangles(int nodes) {
    nlohmann::json j = {{"asset", {{"version", "2.0"}}},
                        {"bufferViews", nlohmann::json::array({{{"buffer", 0}, {"byteLength", 36}}})},
                        {"accessors", nlohmann::json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}}})},
                        {"materials", nlohmann::json::array({{{"name", "paint"}}})},
                        {"meshes", nlohmann::json::array({{{"primitives", nlohmann::json::array({{{"attributes", {{"POSITION", 0}}}, {"material", 0}}})}}})},
                        {"nodes", nlohmann::json::array()},
                        {"scenes", nlohmann::json::array({{{"nodes", nlohmann::json::array()}}})}};
    for (int i = 0; i < nodes; ++i) {
        j["nodes"].push_back({{"mesh", 0}, {"translation", {2.0 * i, 0.0, 0.0}}});
        j["scenes"][0]["nodes"].push_back(i);
    }
    return j;
}
const std::vector<float> triangle_bin = {0, 0, 0, 1, 0, 0, 0, 1, 0};

result<animated_model> import(const std::vector<std::byte>& bytes, const gltf_limits& limits = {}) {
    return import_gltf_bytes(bytes, "column.gltf", {}, limits);
}

TEST(gltf_budgets, nodes_sharing_a_mesh_of_one_material_are_one_submesh) {
    auto r = import(glb(triangles(500), triangle_bin));
    ASSERT_TRUE(r.ok()) << r.err().message;
    EXPECT_EQ(r->mesh.positions.size(), 1500u);
    ASSERT_EQ(r->mesh.submeshes.size(), 1u);
    EXPECT_EQ(r->mesh.submeshes[0].index_count, 1500u);
}

TEST(gltf_budgets, what_the_nodes_place_is_counted_before_anything_is_read) {
    gltf_limits limits;
    limits.max_vertices = 299;
    expect_error(import(glb(triangles(100), triangle_bin), limits), "the scene's nodes place 300 vertices (at most 299)");
}

TEST(gltf_budgets, a_file_past_its_memory_budget_is_refused_naming_the_budget) {
    gltf_limits limits;
    limits.memory_budget = 64 << 10;
    const auto r = import(glb(triangles(2000), triangle_bin), limits);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.err().code, log_code::over_budget) << r.err().message;
    EXPECT_NE(r.err().message.find("past the memory budget of 64 KiB"), std::string::npos) << r.err().message;
}

TEST(gltf_budgets, a_required_extension_pace_does_not_read_is_refused_by_name_and_a_used_one_is_not) {
    nlohmann::json j = triangles(1);
    j["extensionsUsed"] = {"KHR_materials_emissive_strength"};
    EXPECT_TRUE(import(glb(j, triangle_bin)).ok());
    j["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    expect_error(import(glb(j, triangle_bin)), "requires the extension KHR_draco_mesh_compression, which Pace does not read");
}

TEST(gltf_budgets, negative_counts_offsets_and_indices_are_refused_and_extras_are_the_applications) {
    for (auto [where, key] : {std::pair{"bufferViews", "byteStride"}, {"bufferViews", "byteOffset"}, {"accessors", "byteOffset"}}) {
        nlohmann::json j = triangles(1);
        j[where][0][key] = -4;
        expect_error(import(glb(j, triangle_bin)), std::string(1, '"').append(key).append("\": -4 is negative"));
    }
    nlohmann::json j = triangles(1);
    j["scenes"][0]["nodes"] = {-1};
    expect_error(import(glb(j, triangle_bin)), "\"nodes\": -1 is negative");
    j = triangles(1);
    j["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = -2;
    expect_error(import(glb(j, triangle_bin)), "\"POSITION\": -2 is negative");
    j = triangles(1);
    j["extras"] = {{"byteOffset", -1}, {"count", -3}, {"nodes", {-1, -2}}};
    j["nodes"][0]["translation"] = {-1.0, 0.0, -2.0};
    EXPECT_TRUE(import(glb(j, triangle_bin)).ok());
}

TEST(gltf_budgets, a_glb_must_be_version_2_and_its_chunks_inside_the_file) {
    EXPECT_TRUE(import(glb(triangles(1), triangle_bin)).ok());
    expect_error(import(glb(triangles(1), triangle_bin, 1)), "GLB version 1 (Pace reads glTF 2.0, GLB version 2)");
    expect_error(import(glb(triangles(1), triangle_bin, 2, 8)), "the GLB's BIN chunk says 44 bytes; 36 follow its header");
    std::vector<std::byte> cut = glb(triangles(1), triangle_bin);
    cut.erase(cut.end() - 10, cut.end());  // (a resize here reads to GCC 12 as a huge memset)
    expect_error(import(cut), "the GLB header says");
    // A length shorter than the headers: found by fuzzing, it wrapped `length - 20`.
    std::vector<std::byte> short_length = glb(triangles(1), triangle_bin);
    short_length[8] = std::byte{1}, short_length[9] = short_length[10] = short_length[11] = std::byte{0};
    expect_error(import(short_length), "the GLB header says 1 bytes");
}

TEST(gltf_budgets, degenerate_triangles_are_left_out_and_a_mesh_of_only_them_has_none) {
    nlohmann::json j = triangles(1);
    j["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 12}});
    j["accessors"].push_back({{"bufferView", 1}, {"componentType", 5125}, {"count", 6}, {"type", "SCALAR"}});
    j["meshes"][0]["primitives"][0]["indices"] = 1;
    std::vector<float> bin = triangle_bin;
    const std::uint32_t idx[6] = {0, 1, 2, 1, 1, 2};  // a triangle, then one with a corner twice
    for (std::uint32_t i : idx) {
        float f;
        std::memcpy(&f, &i, 4);
        bin.push_back(f);
    }
    j["bufferViews"][1]["byteLength"] = 24;
    auto r = import(glb(j, bin));
    ASSERT_TRUE(r.ok()) << r.err().message;
    EXPECT_EQ(r->mesh.indices, (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST(gltf_budgets, a_mesh_of_no_extent_is_refused) {
    expect_error(import(glb(triangles(1), std::vector<float>(9, 0.5f))), "no extent: every vertex is at (0.500000, 0.500000, 0.500000)");
}

TEST(gltf_budgets, an_attribute_of_another_count_is_refused_before_it_is_read) {
    nlohmann::json j = column_json();
    for (auto& [name, accessor] : j["meshes"][0]["primitives"][0]["attributes"].items())
        if (name == "JOINTS_0") j["accessors"][accessor.get<int>()]["count"] = 2;
    expect_error(import_text(j.dump()), "2 joint sets for");
}

}  // namespace budgets

}  // namespace
}  // namespace pace

namespace pace {
namespace {

TEST(gltf_export, a_fitted_model_is_refused) {
    animated_model m = test::make_column();
    fit_height(m, 1.8f);
    auto bytes = export_gltf(m, false);
    ASSERT_FALSE(bytes.ok());
    EXPECT_NE(bytes.err().message.find("fit_height"), std::string::npos) << bytes.err().message;
}

}  // namespace
}  // namespace pace
