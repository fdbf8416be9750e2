// A frame captured on one backend and replayed on every headless case draws the image the
// capturing backend drew: to the bit for the Pacemark frame, within the shaded tolerance for the
// showcase (lighting, blending and the shadow map's filtering). Every replay runs through the
// validating layer and the API's own validation without a message.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "pace/device/backend_registry.hpp"
#include "pace/stream/barrier.hpp"
#include "pace/capture/capturing_backend.hpp"
#include "pace/capture/replay.hpp"
#include "pace/compare/image_diff.hpp"
#include "pace/scenes/pacemark_scene.hpp"
#include "../support/backend_cases.hpp"
#include "../support/scene_kit.hpp"

namespace pace {
namespace {

constexpr std::uint32_t w = 160, h = 90;

struct captured {
    capture::frame_capture frame;
    image_rgba8 image;
};

captured capture_on(const test::backend_case& at, bool showcase) {
    test::register_backends();
    auto made = make_backend(at.backend, {.width = w, .height = h, .context = at.context, .validation = true,
                                          .validate = true, .gpu_timers = false});
    EXPECT_TRUE(made.ok()) << made.err().message;
    if (!made) return {};
    constexpr std::uint64_t frame = 4;
    auto layer = std::make_unique<capture::capturing_backend>(std::move(*made), frame, w, h);
    capture::capturing_backend& c = *layer;
    std::unique_ptr<backend> b = std::move(layer);
    auto s = pacemark::scene::create(*b, {.instances = showcase ? 300u : 2000u, .width = w, .height = h, .showcase = showcase});
    EXPECT_TRUE(s.ok()) << s.err().message;
    if (!s) return {};
    for (std::uint64_t f = 0; f <= frame; ++f) {
        (*s)->set_frame(f);
        EXPECT_TRUE((*s)->renderer().render().ok());
    }
    EXPECT_TRUE(c.captured());
    auto img = b->read_pixels({});
    EXPECT_TRUE(img.ok());
    EXPECT_EQ(b->counters().errors, 0u);
    return {c.capture(), img ? *img : image_rgba8{}};
}

image_rgba8 replay_on(const test::backend_case& at, const capture::frame_capture& c) {
    auto b = make_backend(at.backend, {.width = c.width, .height = c.height, .context = at.context, .validation = true,
                                       .validate = true, .gpu_timers = false});
    EXPECT_TRUE(b.ok()) << b.err().message;
    if (!b) return {};
    image_rgba8 img;
    {
        auto r = capture::replayer::create(**b, c);
        EXPECT_TRUE(r.ok()) << r.err().message;
        if (!r) return {};
        for (int i = 0; i < 2; ++i) EXPECT_TRUE((*r)->frame().ok());
        auto pixels = (*b)->read_pixels({});
        EXPECT_TRUE(pixels.ok());
        if (pixels) img = *pixels;
    }
    EXPECT_EQ((*b)->counters().errors, 0u) << at.label();
    EXPECT_EQ((*b)->counters().warnings, 0u) << at.label();
    return img;
}

void expect_same(const image_rgba8& replayed, const image_rgba8& captured, const compare::tolerance& t, const std::string& what) {
    auto d = compare::diff(replayed, captured, t);
    ASSERT_TRUE(d.ok()) << what << ": " << d.err().message;
    EXPECT_TRUE(d->within) << what << ": " << compare::summary(*d);
}

TEST(capture_replay, the_pacemark_frame_captured_on_gl_replays_to_the_bit_everywhere) {
    const captured c = capture_on({"gl", "osmesa"}, false);
    ASSERT_FALSE(c.frame.resources.empty());
    for (const test::backend_case& at : test::headless_cases())
        expect_same(replay_on(at, c.frame), c.image, compare::tolerance::exact(), "gl_osmesa -> " + at.label());
}

TEST(capture_replay, the_showcase_captured_on_vk_replays_on_every_case) {
    const captured c = capture_on({"vk", ""}, true);
    ASSERT_FALSE(c.frame.resources.empty());
    for (const test::backend_case& at : test::headless_cases()) {
        const image_rgba8 img = replay_on(at, c.frame);
        // On its own backend the replay is the frame itself.
        expect_same(img, c.image, at.backend == "vk" ? compare::tolerance::exact() : compare::tolerance::shaded(),
                    "vk -> " + at.label());
    }
}


// What a compute pass wrote reaches the capture too: frame 0 writes draw records into a storage
// buffer on the GPU, the captured frame 1 only draws from them, and the capture holds the
// records as the device left them (read back as the frame began), so every case replays it.
TEST(capture_replay, a_frame_drawn_from_records_a_compute_pass_wrote_replays_everywhere) {
    test::register_backends();
    auto made = make_backend("vk", {.width = 64, .height = 64, .validation = true, .validate = true, .gpu_timers = false});
    ASSERT_TRUE(made.ok()) << made.err().message;
    auto layer = std::make_unique<capture::capturing_backend>(std::move(*made), 1, 64, 64);
    capture::capturing_backend& c = *layer;
    std::unique_ptr<backend> b = std::move(layer);
    const char* writer = R"(#version 450
#include "pace.glsl"
layout(local_size_x = 1) in;
PACE_STORAGE(0) writeonly buffer args { uint index_count, instance_count, first_index; int base_vertex; uint first_instance; } a;
void main() { a.index_count = 6u; a.instance_count = 1u; a.first_index = 0u; a.base_vertex = 0; a.first_instance = 0u; }
)";
    ASSERT_TRUE(b->create_program({.name = "app.writer", .compute_source = writer}).ok());
    auto compute = b->create_compute_pipeline({.name = "app.writer", .program = "app.writer"});
    auto args = b->create_buffer({.name = "args", .kind = buffer_kind::storage, .size = sizeof(draw_indexed_arguments)});
    ASSERT_TRUE(compute.ok() && args.ok());
    test::scene_kit kit(*b, 64, 64);
    command_stream first;
    first.bind_compute_pipeline({.pipeline = *compute});
    first.bind_storage({.slot = 0, .buffer = *args});
    first.dispatch({.x = 1, .y = 1, .z = 1});
    first.barrier({.before = access::compute_write, .after = access::indirect});
    ASSERT_TRUE(b->execute(first).ok());
    const pipeline_handle p = kit.pipeline("flat_color", false);
    const parameter_block_handle green = kit.color({0, 1, 0, 1});
    const buffer_handle quad = kit.quad(-0.5f, -0.5f, 0.5f, 0.5f);
    command_stream second;
    kit.begin(second, {}, {0, 0, 0, 1}, clear_color_bit | clear_depth_bit);
    second.bind_pipeline({.pipeline = p});
    second.bind_parameters({.parameters = green});
    second.bind_vertex_buffer({.buffer = quad});
    second.bind_index_buffer({.buffer = kit.quad_indices(), .format = std::uint32_t(index_type::u32)});
    second.bind_instances({.buffer = kit.identity_instance()});
    second.draw_indexed_indirect({.buffer = *args, .draw_count = 1});
    second.end_pass({});
    auto drawn = kit.run(second);
    ASSERT_TRUE(drawn.ok()) << drawn.err().message;
    EXPECT_EQ(drawn->at(32, 32), (rgba8{0, 255, 0, 255}));
    ASSERT_TRUE(c.captured());
    EXPECT_EQ(b->counters().errors, 0u);
    // Through the files, as pace-replay reads them.
    const auto dir = std::filesystem::temp_directory_path() / "pace_capture_compute";
    ASSERT_TRUE(capture::save(c.capture(), dir).ok());
    auto loaded = capture::load(dir);
    ASSERT_TRUE(loaded.ok()) << loaded.err().message;
    bool has_records = false;
    for (const capture::resource& r : loaded->resources)
        if (const auto* buf = std::get_if<capture::buffer_record>(&r.desc); buf && buf->name == "args") {
            std::uint32_t words[5];
            std::memcpy(words, buf->bytes.data(), sizeof words);
            has_records = words[0] == 6 && words[1] == 1;
        }
    EXPECT_TRUE(has_records) << "the capture holds the records the compute pass wrote";
    for (const test::backend_case& at : test::headless_cases())
        expect_same(replay_on(at, *loaded), *drawn, compare::tolerance::exact(), "compute-written records -> " + at.label());
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pace
