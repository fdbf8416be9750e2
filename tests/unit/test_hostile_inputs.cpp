// Inputs a hostile user would try: each is an error that names the input and the problem, and
// none crashes, hangs or reads past a buffer. Each case failed before its fix.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "pace/stream/command_io.hpp"
#include "pace/config/renderer_config.hpp"
#include "pace/base/file_io.hpp"
#include "pace/base/image.hpp"
#include "pace/assets/obj_import.hpp"
#include "test_helpers.hpp"

namespace pace {
namespace {

namespace fs = std::filesystem;

using test::temp_dir;

bool contains(const std::string& s, std::string_view part) { return s.find(part) != std::string::npos; }

// --- OBJ ---

TEST(hostile_obj, form_feed_between_lines_is_an_error_with_its_line) {
    auto m = import_obj_text("v 0 0 0\nv 1 0 0\fv 0 1 0\nf 1 2 3\n", {}, "ff.obj");
    ASSERT_FALSE(m.ok());
    EXPECT_EQ(m.err().code, log_code::parse_error);
    EXPECT_TRUE(contains(m.err().message, "ff.obj:2: control character 0x0c")) << m.err().message;
}

TEST(hostile_obj, a_bare_v_line_is_an_error_with_its_line) {
    auto m = import_obj_text("v 0 0 0\nv 1 0 0\nv\nf 1 2 3\n", {}, "bare.obj");
    ASSERT_FALSE(m.ok());
    EXPECT_TRUE(contains(m.err().message, "bare.obj:3: 'v' needs 3 to 7 numbers")) << m.err().message;
    auto vn = import_obj_text("v 0 0 0\nvn 0 1\n", {}, "vn.obj");
    ASSERT_FALSE(vn.ok());
    EXPECT_TRUE(contains(vn.err().message, "vn.obj:2: 'vn' needs 3 numbers")) << vn.err().message;
    auto inf = import_obj_text("v 0 0 1e999\n", {}, "inf.obj");
    ASSERT_FALSE(inf.ok());
    EXPECT_TRUE(contains(inf.err().message, "inf.obj:1: 'v': '1e999' is not a finite number")) << inf.err().message;
}

TEST(hostile_obj, face_index_zero_is_refused) {
    auto m = import_obj_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", {}, "zero.obj");
    ASSERT_FALSE(m.ok());
    EXPECT_TRUE(contains(m.err().message, "zero.obj:4: vertex '0'")) << m.err().message;
}

TEST(hostile_obj, mtllib_outside_the_obj_folder_is_refused_at_once) {
    temp_dir d;
    const auto obj = d.write("mesh/box.obj", "mtllib ../../../../dev/zero\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const auto start = std::chrono::steady_clock::now();
    auto m = import_obj(obj);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
    ASSERT_FALSE(m.ok());
    EXPECT_EQ(m.err().code, log_code::invalid_path);
    EXPECT_TRUE(contains(m.err().message, "mtllib '../../../../dev/zero' leaves the folder")) << m.err().message;
    const auto abs = d.write("abs.obj", "mtllib /etc/passwd\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    auto a = import_obj(abs);
    ASSERT_FALSE(a.ok());
    EXPECT_EQ(a.err().code, log_code::invalid_path);
}

TEST(hostile_obj, mtllib_beside_the_obj_is_read) {
    temp_dir d;
    d.write("m/red.mtl", "newmtl red\nKd 1 0 0\nmap_Kd tex/red.png\n");
    const auto obj = d.write("m/tri.obj", "mtllib red.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n");
    auto m = import_obj(obj);
    ASSERT_TRUE(m.ok()) << m.err().message;
    ASSERT_EQ(m->materials.size(), 1u);
    EXPECT_FLOAT_EQ(m->materials[0].diffuse.r, 1.0f);
    EXPECT_EQ(fs::path(m->materials[0].diffuse_texture), (d.path / "m/tex/red.png").lexically_normal());
}

TEST(hostile_obj, map_kd_outside_the_folder_is_refused) {
    temp_dir d;
    d.write("red.mtl", "newmtl red\nKd 1 0 0\nmap_Kd ../../secret.png\n");
    const auto obj = d.write("tri.obj", "mtllib red.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n");
    auto m = import_obj(obj);
    ASSERT_FALSE(m.ok());
    EXPECT_EQ(m.err().code, log_code::invalid_path);
    EXPECT_TRUE(contains(m.err().message, "map_Kd '../../secret.png'")) << m.err().message;
}

TEST(hostile_obj, a_device_or_a_huge_file_is_refused_without_reading_it) {
    auto dev = import_obj("/dev/zero");
    ASSERT_FALSE(dev.ok());
    EXPECT_EQ(dev.err().code, log_code::io_error);
    EXPECT_TRUE(contains(dev.err().message, "/dev/zero: not a regular file")) << dev.err().message;
    temp_dir d;
    const auto huge = d.path / "sparse.obj";
    std::ofstream(huge).close();
    fs::resize_file(huge, 1ull << 30);  // 1 GiB of holes: nothing on disk, refused by its size
    const auto start = std::chrono::steady_clock::now();
    auto m = import_obj(huge);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
    ASSERT_FALSE(m.ok());
    EXPECT_EQ(m.err().code, log_code::input_too_large);
    EXPECT_TRUE(contains(m.err().message, "the OBJ is 1024 MiB; the limit is 128 MiB")) << m.err().message;
}

// Inputs the fuzzers found (fuzz/corpus/*/regression-*): each imports whole or fails cleanly.
TEST(hostile_obj, fuzzer_findings_import_whole_or_fail_cleanly) {
    int seen = 0;
    for (const auto& e : fs::directory_iterator(fs::path(PACE_FUZZ_CORPUS_DIR) / "obj_text")) {
        if (e.path().filename().string().rfind("regression-", 0) != 0) continue;
        ++seen;
        auto bytes = read_file(e.path(), max_obj_bytes, "OBJ");
        ASSERT_TRUE(bytes.ok()) << bytes.err().message;
        const std::size_t nul = bytes->find('\0');
        auto m = import_obj_text(std::string_view(*bytes).substr(0, nul),
                                 nul == std::string::npos ? std::string_view{} : std::string_view(*bytes).substr(nul + 1),
                                 e.path().filename().string());
        if (!m) continue;  // an error is a clean end
        for (std::uint32_t i : m->indices) ASSERT_LT(i, m->positions.size()) << e.path();
        if (!m->uvs.empty()) {
            EXPECT_EQ(m->uvs.size(), m->positions.size()) << e.path();
        }
    }
    EXPECT_GE(seen, 1) << "the regression inputs are in " << PACE_FUZZ_CORPUS_DIR;
}

// --- renderer configuration ---

TEST(hostile_config, deep_nesting_is_an_error_not_a_stack_overflow) {
    std::string text = "{\"passes\": ";
    text += std::string(100000, '[') + std::string(100000, ']') + "}";
    auto c = config::parse_renderer_config(text, "deep.json");
    ASSERT_FALSE(c.ok());
    EXPECT_EQ(c.err().code, log_code::nesting_too_deep);
    EXPECT_TRUE(contains(c.err().message, "deep.json:1: nested deeper than 32 levels")) << c.err().message;
}

TEST(hostile_config, numbers_past_a_double_are_an_error) {
    auto c = config::parse_renderer_config(R"({"passes": [{"type": "clear", "clear_color": [1e309, 0, 0]}]})", "big.json");
    ASSERT_FALSE(c.ok());
    EXPECT_TRUE(contains(c.err().message, "big.json")) << c.err().message;
}

TEST(hostile_config, a_light_direction_that_overflows_a_float_is_refused_with_its_line) {
    auto c = config::parse_renderer_config("{\"passes\": [\n{\"type\": \"shadow_map\",\n \"direction\": [1e300, -1, 0]}]}",
                                           "dir.json");
    ASSERT_FALSE(c.ok());
    EXPECT_TRUE(contains(c.err().message, "dir.json:3: pass 1: 'direction' must hold numbers from -1e6 to 1e6"))
        << c.err().message;
}

TEST(hostile_config, a_device_is_not_read) {
    auto c = config::load_renderer_config("/dev/zero");
    ASSERT_FALSE(c.ok());
    EXPECT_TRUE(contains(c.err().message, "/dev/zero: not a regular file")) << c.err().message;
}

// --- command streams ---

TEST(hostile_stream, a_line_of_spaces_is_skipped) {
    auto s = parse_text("   \nend_pass\n \t\n");
    // A tab is not a separator: "\t" is an unknown command, reported with its line.
    ASSERT_FALSE(s.ok());
    EXPECT_TRUE(contains(s.err().message, "line 3: unknown command")) << s.err().message;
    auto ok = parse_text("    \nend_pass\n      \n");
    ASSERT_TRUE(ok.ok()) << ok.err().message;
    EXPECT_EQ(ok->command_count(), 1u);
}

TEST(hostile_stream, a_truncated_or_lying_file_is_refused) {
    command_stream s;
    s.end_pass({});
    temp_dir d;
    ASSERT_TRUE(save_stream(s, d.path / "s.pcmd").ok());
    auto bytes = read_file(d.path / "s.pcmd", max_stream_file_bytes, "stream");
    ASSERT_TRUE(bytes.ok());
    auto whole = load_stream_bytes(std::as_bytes(std::span(bytes->data(), bytes->size())), "s.pcmd");
    ASSERT_TRUE(whole.ok()) << whole.err().message;
    EXPECT_EQ(whole->hash(), s.hash());
    for (std::size_t n = 0; n < bytes->size(); ++n) {
        auto cut = load_stream_bytes(std::as_bytes(std::span(bytes->data(), n)), "s.pcmd");
        EXPECT_FALSE(cut.ok()) << n;
    }
    std::string lying = *bytes;
    lying[8] = char(0xff);  // the command arena's size
    EXPECT_FALSE(load_stream_bytes(std::as_bytes(std::span(lying.data(), lying.size())), "s.pcmd").ok());
}

// --- images ---

TEST(hostile_image, a_tga_claiming_16384_squared_is_refused_before_decoding) {
    // An 18-byte TGA header: uncompressed true colour, 16384x16384, 32 bits.
    const unsigned char tga[18] = {0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0x00, 0x40, 0x00, 0x40, 32, 8};
    temp_dir d;
    d.write("claim.tga", std::string(reinterpret_cast<const char*>(tga), sizeof tga));
    auto png_only = read_png(d.path / "claim.tga");
    ASSERT_FALSE(png_only.ok());
    EXPECT_TRUE(contains(png_only.err().message, "not a PNG file")) << png_only.err().message;
    const auto start = std::chrono::steady_clock::now();
    auto any = read_png(d.path / "claim.tga", image_read_options{.any_format = true, .max_side = 8192});
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
    ASSERT_FALSE(any.ok());
    EXPECT_EQ(any.err().code, log_code::input_too_large);
    EXPECT_TRUE(contains(any.err().message, "16384x16384 is over the limit")) << any.err().message;
}

TEST(hostile_image, a_full_disk_fails_the_write) {
    image_rgba8 img{2, 2, std::vector<std::uint8_t>(16, 255)};
    auto s = write_png(img, "/dev/full");
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.err().code, log_code::io_error);
    EXPECT_TRUE(contains(s.err().message, "/dev/full")) << s.err().message;
}

// --- paths ---

TEST(resolve_beside, keeps_paths_inside_the_owner_folder) {
    EXPECT_TRUE(resolve_beside("a/b/x.obj", "c/d.mtl", "mtllib").ok());
    EXPECT_TRUE(resolve_beside("a/b/x.obj", "c/../d.mtl", "mtllib").ok());
    EXPECT_EQ(resolve_beside("a/b/x.obj", "../d.mtl", "mtllib").err().code, log_code::invalid_path);
    EXPECT_EQ(resolve_beside("a/b/x.obj", "c/../../d.mtl", "mtllib").err().code, log_code::invalid_path);
    EXPECT_EQ(resolve_beside("x.obj", "/etc/passwd", "mtllib").err().code, log_code::invalid_path);
    EXPECT_EQ(resolve_beside("x.obj", "", "mtllib").err().code, log_code::invalid_path);
}

}  // namespace
}  // namespace pace
