// The whole frame pipeline is deterministic: the command stream's hash and the image are the same
// for 1, 2 and 4 worker threads and for the serial and threaded (render thread) pipelines, on
// every backend.
#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <cstring>
#include <set>

#include "pace/device/backend_registry.hpp"
#include "pace/passes/default_pass.hpp"
#include "pace/frame/instance.hpp"
#include "pace/gl/gl_backend.hpp"
#include "pace/device/render_thread.hpp"
#include "pace/vk/vk_backend.hpp"
#include "pace/scenes/pacemark_scene.hpp"

namespace pace {
namespace {

struct frame_result {
    std::uint64_t hash = 0;
    std::uint32_t visible = 0;
    std::vector<std::uint8_t> pixels;  // empty on null
    std::uint32_t parts = 0;           // pieces the frame went to the backend in
};

frame_result render_frames(const std::string& api, bool threaded, std::uint32_t threads) {
    const backend_options bo{.width = 320, .height = 180, .validation = api != "null", .validate = true, .gpu_timers = false};
    auto b = threaded ? make_render_thread_backend(api, bo) : make_backend(api, bo);
    EXPECT_TRUE(b.ok()) << b.err().message;
    if (!b) return {};
    auto s = pacemark::scene::create(**b, {.instances = 60'000, .width = 320, .height = 180});
    EXPECT_TRUE(s.ok());
    (*s)->renderer().set_threads(threads);
    // Several frames, so the threaded pipeline has frames in flight when the last is read.
    for (std::uint64_t f = 30; f <= 33; ++f) {
        (*s)->set_frame(f);
        EXPECT_TRUE((*s)->renderer().render().ok());
    }
    EXPECT_TRUE((*b)->finish().ok());
    frame_result out{(*s)->renderer().frame_hash(), (*s)->renderer().stats().visible_instances, {}};
    if (api != "null") {
        auto img = (*b)->read_pixels({});
        EXPECT_TRUE(img.ok());
        if (img) out.pixels = std::move(img->pixels);
    }
    EXPECT_EQ((*b)->counters().errors, 0u);
    return out;
}

class pipeline_determinism : public ::testing::TestWithParam<std::string> {};

TEST_P(pipeline_determinism, same_stream_and_image_for_any_threads_serial_or_threaded) {
    gl::register_gl_backend();
    vk::register_vk_backend();
    const tbb::global_control allow_four(tbb::global_control::max_allowed_parallelism, 4);
    const frame_result reference = render_frames(GetParam(), false, 1);
    EXPECT_GT(reference.visible, 5000u);
    for (bool threaded : {false, true})
        for (std::uint32_t threads : {1u, 2u, 4u}) {
            if (!threaded && threads == 1) continue;
            SCOPED_TRACE((threaded ? "threaded, " : "serial, ") + std::to_string(threads) + " threads");
            const frame_result r = render_frames(GetParam(), threaded, threads);
            EXPECT_EQ(r.hash, reference.hash);
            EXPECT_EQ(r.visible, reference.visible);
            EXPECT_TRUE(r.pixels == reference.pixels);
        }
}

// 300 quads, each its own material: 300 batches in five draw ranges, which Vulkan records into
// one secondary each, side by side.
frame_result render_materials(const std::string& api, bool threaded, std::uint32_t threads, std::uint64_t* vk_buffers,
                              std::uint32_t intermediary = 0) {
    const backend_options bo{.width = 120, .height = 90, .validation = api != "null", .validate = true, .gpu_timers = false};
    auto b = threaded ? make_render_thread_backend(api, bo) : make_backend(api, bo);
    EXPECT_TRUE(b.ok()) << b.err().message;
    if (!b) return {};
    frame_result out;
    {
        scene_database db(**b);
        renderer r(**b, db, 120, 90);
        r.set_threads(threads);
        r.set_intermediary_submission(intermediary);
        auto world = std::make_unique<default_pass>("world");
        default_pass& w = *world;
        r.add_pass(std::move(world));
        mesh_data quad{.name = "quad"};
        quad.positions = {{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {-0.5f, 0.5f, 0}};
        quad.indices = {0, 1, 2, 0, 2, 3};
        quad.submeshes = {{0, 6, 0}};
        auto pipeline = (*b)->create_pipeline({.name = "quads", .program = "flat_color", .format = interleaved_format(quad)});
        EXPECT_TRUE(pipeline.ok());
        std::vector<parameter_block_handle> blocks;
        for (std::uint32_t i = 0; i < 300; ++i) {
            parameter_block_desc pd{.name = "quad"};
            pd.set_constants(glm::vec4(float(i % 7) / 6.0f, float(i % 11) / 10.0f, float(i % 13) / 12.0f, 1.0f));
            blocks.push_back(*(*b)->create_parameter_block(pd));
            auto m = db.add_material({.name = "quad", .passes = {{*pipeline, blocks.back()}}});
            auto mesh = db.add_mesh(quad, std::span(&*m, 1));
            r.submit(instance(*mesh, glm::translate(glm::mat4(1.0f), {float(i % 20) + 0.5f, float(i / 20) + 0.5f, 0.0f})));
        }
        w.camera.look_at({0, 0, 1}, {0, 0, 0});
        w.camera.set_orthographic(0, 20, 0, 15, 0.1f, 10.0f);
        const std::vector<named_count> before = (*b)->details();
        EXPECT_TRUE(r.render().ok());
        EXPECT_TRUE((*b)->finish().ok());
        out = {r.frame_hash(), r.stats().draws, {}, r.stats().parts};
        EXPECT_EQ(r.last_stream().counts().of(command_type::begin_range), 5u);
        if (vk_buffers)
            for (const named_count& after : (*b)->details())
                for (const named_count& was : before)
                    if (after.name == "command_buffers" && was.name == after.name) *vk_buffers = after.value - was.value;
        if (api != "null") {
            auto img = (*b)->read_pixels({});
            EXPECT_TRUE(img.ok());
            if (img) out.pixels = std::move(img->pixels);
        }
        for (parameter_block_handle p : blocks) (void)(*b)->destroy(p);
    }
    EXPECT_EQ((*b)->counters().errors, 0u);
    EXPECT_EQ((*b)->counters().warnings, 0u);
    return out;
}

TEST_P(pipeline_determinism, draw_ranges_give_the_same_stream_and_image_for_any_threads) {
    gl::register_gl_backend();
    vk::register_vk_backend();
    const tbb::global_control allow_four(tbb::global_control::max_allowed_parallelism, 4);
    std::uint64_t buffers = 0;
    const frame_result reference = render_materials(GetParam(), false, 1, &buffers);
    EXPECT_EQ(reference.visible, 300u);  // draws
    // Vulkan: the primary, the pass's own secondary and one secondary per range.
    if (GetParam() == "vk") {
        EXPECT_EQ(buffers, 1u + 1u + 5u);
    }
    if (GetParam() != "null") {
        // Every quad drawn in its own colour (the 300 colours are distinct); they tile the view.
        std::set<std::uint32_t> colours;
        for (std::size_t p = 0; p + 3 < reference.pixels.size(); p += 4) {
            std::uint32_t c;
            std::memcpy(&c, &reference.pixels[p], 4);
            colours.insert(c);
        }
        EXPECT_EQ(colours.size(), 300u);
    }
    EXPECT_EQ(reference.parts, 1u);
    for (bool threaded : {false, true})
        for (std::uint32_t threads : {2u, 4u}) {
            SCOPED_TRACE((threaded ? "threaded, " : "serial, ") + std::to_string(threads) + " threads");
            const frame_result r = render_materials(GetParam(), threaded, threads, nullptr);
            EXPECT_EQ(r.hash, reference.hash);
            EXPECT_TRUE(r.pixels == reference.pixels);
        }
    // Intermediary submission: the frame goes over in pieces once 64 jobs are encoded (after
    // each of the first four ranges of 64, the last 44 with the end of the frame); the stream
    // and the image stay the same.
    for (bool threaded : {false, true}) {
        SCOPED_TRACE(threaded ? "intermediary, threaded" : "intermediary, serial");
        const frame_result r = render_materials(GetParam(), threaded, 2, nullptr, 64);
        EXPECT_EQ(r.parts, 5u);
        EXPECT_EQ(r.hash, reference.hash);
        EXPECT_TRUE(r.pixels == reference.pixels);
    }
    // A threshold above the frame's jobs hands it over whole.
    EXPECT_EQ(render_materials(GetParam(), false, 2, nullptr, 1000).parts, 1u);
}

INSTANTIATE_TEST_SUITE_P(backends, pipeline_determinism, ::testing::Values("null", "gl", "vk"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace pace
