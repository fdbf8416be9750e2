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
    expect_error(import_text(deep), "JSON nested 10000 deep (at most 64)");
}

TEST(gltf_import, not_gltf_and_a_short_glb_are_errors) {
    expect_error(import_text("not a glTF file"), "column.gltf: ");
    expect_error(import_text(std::string("glTF\x02\0\0\0", 8)), "a GLB whose JSON chunk is cut short");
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
