// Frame capture and replay on the null backend: a captured frame replays to the same stream, a
// handle reused after a destroy is mapped to the new one, and a hostile capture is an error
// naming what is wrong, never a crash.
#include <gtest/gtest.h>

#include <fstream>

#include "pace/capture/capture.hpp"
#include "pace/capture/capturing_backend.hpp"
#include "pace/capture/replay.hpp"
#include "pace/device/null_backend.hpp"
#include "pace/scenes/pacemark_scene.hpp"
#include "pace/device/validating_backend.hpp"
#include "test_helpers.hpp"

namespace pace {
namespace {

using capture::capturing_backend;
using capture::frame_capture;

// The Pacemark frame `frame` captured on null, with the stream the renderer made for it.
struct captured_pacemark {
    frame_capture capture;
    std::uint64_t stream_hash = 0;
};

captured_pacemark capture_pacemark(std::uint64_t frame, std::uint32_t intermediary = 0) {
    auto layer = std::make_unique<capturing_backend>(make_null_backend({.width = 64, .height = 64}), frame, 64, 64);
    capturing_backend& c = *layer;
    std::unique_ptr<backend> b = std::move(layer);
    auto s = pacemark::scene::create(*b, {.instances = 200, .width = 64, .height = 64});
    EXPECT_TRUE(s.ok());
    if (!s) return {};
    (*s)->renderer().set_intermediary_submission(intermediary);
    captured_pacemark out;
    for (std::uint64_t f = 0; f <= frame + 1; ++f) {
        (*s)->set_frame(f);
        EXPECT_TRUE((*s)->renderer().render().ok());
        if (f == frame) out.stream_hash = (*s)->renderer().last_stream().hash();
    }
    EXPECT_TRUE(c.captured());
    out.capture = c.capture();
    return out;
}

TEST(capture, a_captured_frame_replays_to_the_same_stream) {
    const captured_pacemark p = capture_pacemark(3);
    ASSERT_FALSE(p.capture.resources.empty());
    EXPECT_EQ(p.capture.backend, "null");
    EXPECT_EQ(p.capture.width, 64u);
    EXPECT_EQ(p.capture.stream.hash(), p.stream_hash);
    // Through a folder and back, then replayed on a fresh backend through the validating layer.
    test::temp_dir dir;
    ASSERT_TRUE(capture::save(p.capture, dir.path / "frame").ok());
    auto loaded = capture::load(dir.path / "frame");
    ASSERT_TRUE(loaded.ok()) << loaded.err().message;
    EXPECT_EQ(loaded->resources.size(), p.capture.resources.size());
    EXPECT_EQ(loaded->stream.hash(), p.stream_hash);
    auto b = make_validating_backend(make_null_backend(), {.default_width = 64, .default_height = 64});
    auto r = capture::replayer::create(*b, *loaded);
    ASSERT_TRUE(r.ok()) << r.err().message;
    // A fresh backend hands out the handles in the same order, so the stream is the same.
    EXPECT_EQ((*r)->stream().hash(), p.stream_hash);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE((*r)->frame().ok());
    EXPECT_EQ(b->counters().errors, 0u);
    EXPECT_EQ(b->counters().draws, 3 * p.capture.stream.counts().draws);
}

TEST(capture, only_what_the_frame_uses_is_taken) {
    capturing_backend c(make_null_backend(), 0, 16, 16);
    const std::byte bytes[16]{};
    auto used = c.create_buffer({.name = "used", .initial_data = bytes});
    (void)c.create_buffer({.name = "unused", .initial_data = bytes});
    (void)c.create_texture({.name = "unsampled", .width = 1, .height = 1});
    command_stream s;
    s.begin_pass({});
    s.bind_vertex_buffer({.stream = 0, .buffer = *used});
    s.end_pass({});
    ASSERT_TRUE(c.execute(s).ok());
    ASSERT_EQ(c.capture().resources.size(), 1u);
    EXPECT_EQ(std::get<capture::buffer_record>(c.capture().resources[0].desc).name, "used");
}

TEST(capture, a_frame_in_intermediary_parts_is_captured_whole) {
    const captured_pacemark whole = capture_pacemark(2);
    const captured_pacemark parts = capture_pacemark(2, 50);
    EXPECT_EQ(parts.capture.stream.counts().draws, whole.capture.stream.counts().draws);
    EXPECT_GT(parts.capture.stream.counts().draws, 0u);
}

TEST(capture, handles_reused_after_a_destroy_map_to_the_new_ones) {
    capturing_backend c(make_null_backend(), 0, 16, 16);
    const std::byte bytes[16]{};
    // A first buffer, destroyed: the second takes its slot with the next generation.
    auto gone = c.create_buffer({.name = "gone", .kind = buffer_kind::vertex, .initial_data = bytes});
    ASSERT_TRUE(gone.ok());
    ASSERT_TRUE(c.destroy(*gone).ok());
    auto kept = c.create_buffer({.name = "kept", .kind = buffer_kind::vertex, .initial_data = bytes});
    ASSERT_TRUE(kept.ok());
    ASSERT_EQ(kept->generation, 2u);
    auto pipeline = c.create_pipeline({.name = "flat", .program = "flat_color",
                                       .format = vertex_format::interleaved({{vertex_semantic::position, vertex_type::float3}})});
    ASSERT_TRUE(pipeline.ok());
    const std::byte update[4]{std::byte{7}, std::byte{7}, std::byte{7}, std::byte{7}};
    ASSERT_TRUE(c.update_buffer(*kept, 4, update).ok());
    command_stream s;
    s.begin_pass({});
    s.bind_pipeline({.pipeline = *pipeline});
    s.bind_vertex_buffer({.stream = 0, .buffer = *kept});
    s.end_pass({});
    ASSERT_TRUE(c.execute(s).ok());
    ASSERT_TRUE(c.captured());
    const frame_capture& f = c.capture();
    ASSERT_EQ(f.resources.size(), 2u);  // the destroyed buffer is not there
    const auto& b = std::get<capture::buffer_record>(f.resources[0].desc);
    EXPECT_EQ(b.name, "kept");
    EXPECT_EQ(b.bytes[4], std::byte{7});  // the update since creation is in it
    // Replayed, the buffer is generation 1 and the stream says so.
    auto fresh = make_null_backend();
    auto r = capture::replayer::create(*fresh, f);
    ASSERT_TRUE(r.ok()) << r.err().message;
    bool seen = false;
    dispatch((*r)->stream(), [&](const auto& cmd) {
        if constexpr (std::is_same_v<std::remove_cvref_t<decltype(cmd)>, bind_vertex_buffer_cmd>) {
            EXPECT_EQ(cmd.buffer.generation, 1u);
            seen = true;
        }
    });
    EXPECT_TRUE(seen);
}

// --- hostile captures ---------------------------------------------------------------------

// A small capture's three files, for the tests to spoil one part of.
struct capture_files {
    std::string manifest;
    std::vector<std::byte> data;
    std::vector<std::byte> stream;
};

capture_files small_capture() {
    capturing_backend c(make_null_backend(), 0, 16, 16);
    const std::byte texel[4]{};
    // A texture and a target's texture sampled by a parameter block: the frame draws into the
    // target and binds the block, so it uses all four.
    auto t = c.create_texture({.name = "t", .width = 1, .height = 1, .pixels = texel});
    auto target = c.create_render_target({.name = "rt", .width = 8, .height = 8});
    auto tt = c.target_texture(*target);
    parameter_block_desc pd{.name = "p", .textures = {{*t, {}}, {*tt, {}}}};
    pd.set_constants(glm::vec4(1.0f));
    auto p = c.create_parameter_block(pd);
    command_stream s;
    s.begin_pass({.target = *target});
    s.end_pass({});
    s.begin_pass({});
    s.bind_parameters({.parameters = *p});
    s.end_pass({});
    EXPECT_TRUE(c.execute(s).ok());
    test::temp_dir dir;
    EXPECT_TRUE(capture::save(c.capture(), dir.path).ok());
    auto slurp = [&](const char* name) {
        std::ifstream f(dir.path / name, std::ios::binary);
        std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
        return text;
    };
    capture_files out{slurp("capture.json"), {}, {}};
    const std::string data = slurp("data.bin"), stream = slurp("frame.pace");
    out.data.assign(reinterpret_cast<const std::byte*>(data.data()), reinterpret_cast<const std::byte*>(data.data()) + data.size());
    out.stream.assign(reinterpret_cast<const std::byte*>(stream.data()),
                      reinterpret_cast<const std::byte*>(stream.data()) + stream.size());
    return out;
}

result<frame_capture> parse(const capture_files& f) { return capture::parse(f.manifest, f.data, f.stream, "cap"); }

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "no '" << from << "' in the manifest";
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

TEST(capture_hostile, the_small_capture_itself_parses) {
    const capture_files f = small_capture();
    auto c = parse(f);
    ASSERT_TRUE(c.ok()) << c.err().message;
    EXPECT_EQ(c->resources.size(), 4u);
}

TEST(capture_hostile, each_broken_manifest_is_its_own_error) {
    const capture_files good = small_capture();
    struct spoiled {
        std::string manifest;
        log_code code;
        const char* says;
    };
    const spoiled cases[] = {
        {"", log_code::capture_format, "not a JSON object"},
        {"[1, 2]", log_code::capture_format, "not a JSON object"},
        {std::string(100000, '['), log_code::nesting_too_deep, "nested deeper than 16"},
        {replaced(good.manifest, "\"pace_capture\":1", "\"pace_capture\":7"), log_code::capture_format, "capture format 7"},
        {replaced(good.manifest, "\"width\":16", "\"width\":0"), log_code::capture_format, "size must not be 0"},
        {replaced(good.manifest, "\"width\":16", "\"width\":1e300"), log_code::capture_format, "'width' must be a whole number"},
        {replaced(good.manifest, "\"kind\":\"texture\"", "\"kind\":\"sampler\""), log_code::capture_format, "unknown kind 'sampler'"},
        {replaced(good.manifest, "\"format\":\"rgba8\"", "\"format\":\"rgba9\""), log_code::capture_format,
         "'format' must be one of rgba8, srgb8_alpha8, depth32f"},
        {replaced(good.manifest, "\"data\":[0,4]", "\"data\":[0,400000]"), log_code::capture_data_range, "lies outside data.bin"},
        {replaced(good.manifest, "\"data\":[0,4]", "\"data\":[18446744073709551615,4]"), log_code::capture_data_range,
         "lies outside data.bin"},
        {replaced(good.manifest, "\"handle\":[0,1],\"name\":\"t\"", "\"handle\":[0,0],\"name\":\"t\""), log_code::capture_format,
         "generation from 1"},
        // The parameter block names a texture that comes after it.
        {replaced(good.manifest, "\"textures\":[[[0,1]", "\"textures\":[[[9,1]"), log_code::capture_reference,
         "is not an earlier texture"},
        {replaced(good.manifest, "\"target\":[0,1]", "\"target\":[5,5]"), log_code::capture_reference,
         "is not an earlier render target"},
    };
    for (const spoiled& s : cases) {
        capture_files f = good;
        f.manifest = s.manifest;
        auto c = parse(f);
        ASSERT_FALSE(c.ok()) << s.says;
        EXPECT_EQ(c.err().code, s.code) << c.err().message;
        EXPECT_NE(c.err().message.find(s.says), std::string::npos) << c.err().message;
    }
}

TEST(capture_hostile, a_broken_stream_file_is_an_error) {
    capture_files f = small_capture();
    f.stream.resize(f.stream.size() / 2);
    auto c = parse(f);
    ASSERT_FALSE(c.ok());
    EXPECT_NE(c.err().message.find("cap/frame.pace"), std::string::npos) << c.err().message;
}

TEST(capture_hostile, a_missing_folder_or_file_is_named) {
    auto none = capture::load("/nonexistent/capture");
    ASSERT_FALSE(none.ok());
    EXPECT_EQ(none.err().code, log_code::file_not_found);
    test::temp_dir dir;
    dir.write("capture.json", "{}");
    auto partial = capture::load(dir.path);
    ASSERT_FALSE(partial.ok());
    EXPECT_NE(partial.err().message.find("data.bin"), std::string::npos) << partial.err().message;
}

TEST(capture_hostile, a_stream_naming_a_resource_the_capture_lacks_is_refused_by_the_validating_layer) {
    frame_capture c;
    c.width = c.height = 16;
    c.stream.begin_pass({});
    c.stream.bind_pipeline({.pipeline = pipeline_handle{3, 9}});  // never captured
    c.stream.end_pass({});
    auto inner = make_null_backend();
    backend* null = inner.get();
    auto b = make_validating_backend(std::move(inner), {.default_width = 16, .default_height = 16});
    auto r = capture::replayer::create(*b, c);
    ASSERT_TRUE(r.ok());
    test::log_capture log;
    EXPECT_FALSE((*r)->frame().ok());
    EXPECT_TRUE(log.saw(log_code::invalid_handle) || log.saw(log_code::stale_handle));
    EXPECT_EQ(null->counters().errors, 0u);  // the backend never saw it
}

TEST(capture_hostile, a_resource_the_backend_refuses_fails_the_replay_by_name) {
    frame_capture c;
    c.width = c.height = 16;
    c.resources.push_back({{0, 1}, capture::texture_record{.name = "huge", .width = 1u << 20, .height = 1}});
    auto b = make_validating_backend(make_null_backend(), {.default_width = 16, .default_height = 16});
    auto r = capture::replayer::create(*b, c);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.err().message.find("resource 0 (texture)"), std::string::npos) << r.err().message;
}

}  // namespace
}  // namespace pace
