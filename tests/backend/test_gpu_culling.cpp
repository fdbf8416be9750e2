// GPU culling (gpu_culling.hpp) against the CPU path on every backend: a field of instances in
// three LOD levels and two variants, drawn by two renderers from the same set while the camera
// moves in and out, gives the same image to the bit in every frame (each instance's level shown
// as its colour, so a level picked differently shows), and the device's counts of instances
// per level and outside the frustum are the CPU's.
#include <random>

#include "backend_fixture.hpp"
#include "pace/passes/default_pass.hpp"
#include "pace/frame/instance.hpp"
#include "pace/frame/renderer.hpp"
#include "pace/frame/scene_database.hpp"
#include "gpu_culling.hpp"  // frame/src: refusal()

namespace pace::test {
namespace {

mesh_data quad_mesh(const std::string& name) {
    mesh_data m;
    m.name = name;
    m.positions = {{-0.5f, -0.5f, 0.0f}, {0.5f, -0.5f, 0.0f}, {0.5f, 0.5f, 0.0f}, {-0.5f, 0.5f, 0.0f}};
    m.indices = {0, 1, 2, 0, 2, 3};
    m.submeshes = {{0, 6, 0}};
    m.materials = {{name}};
    return m;
}

class gpu_culling_test : public backend_test {
protected:
    struct field {
        std::unique_ptr<scene_database> db;
        std::unique_ptr<instance_set> set;
    };
    // n quads facing +z at distinct depths (no two surfaces meet at one depth), turned about z
    // and scaled at random, in `levels` meshes and two variants (white and grey).
    field make_field(std::uint32_t n, std::uint32_t levels, blend_mode blend = blend_mode::opaque) {
        field f{std::make_unique<scene_database>(*b), nullptr};
        const mesh_data quad = quad_mesh("quad");
        const pipeline_handle p = kit->pipeline({.name = "test.flat", .program = "flat_color",
                                                 .format = interleaved_format(quad), .cull = cull_mode::none,
                                                 .depth_test = true, .depth_write = blend == blend_mode::opaque,
                                                 .blend = blend});
        crowd_model model{.hysteresis = 0.2f};
        const float thresholds[3] = {14.0f, 6.0f, 0.0f};
        for (std::uint32_t l = 0; l < levels; ++l) {
            auto m = f.db->add_material({.name = "level" + std::to_string(l), .passes = {{p, color({1, 1, 1, 1})}},
                                         .translucent = blend != blend_mode::opaque});
            auto mesh = f.db->add_mesh(quad_mesh("level" + std::to_string(l)), std::span(&*m, 1));
            EXPECT_TRUE(mesh.ok());
            model.levels.push_back({.mesh = *mesh, .min_pixels = l + 1 == levels ? 0.0f : thresholds[l]});
        }
        for (glm::vec4 c : {glm::vec4(1, 1, 1, 1), glm::vec4(0.6f, 0.6f, 0.6f, 1)}) {
            auto m = f.db->add_material({.name = "variant", .passes = {{p, color(c)}}, .translucent = blend != blend_mode::opaque});
            model.variants.push_back(*m);
        }
        auto set = instance_set::create(*f.db, model);
        EXPECT_TRUE(set.ok()) << set.err().message;
        f.set = std::make_unique<instance_set>(std::move(*set));
        std::mt19937 rng(7);
        std::uniform_real_distribution<float> unit(0.0f, 1.0f);
        for (std::uint32_t i = 0; i < n; ++i) {
            const float angle = unit(rng) * 6.2831853f;
            f.set->add({.position = {unit(rng) * 24.0f - 12.0f, unit(rng) * 24.0f - 12.0f, -1.0f - 0.0625f * float(i)},
                        .rotation = glm::angleAxis(angle, glm::vec3(0, 0, 1)),
                        .scale = 0.5f + unit(rng),
                        .tint = pack_tint({unit(rng), unit(rng), unit(rng), 1.0f}),
                        .variant = std::uint8_t(i % 2)});
        }
        return f;
    }
    std::unique_ptr<renderer> make_renderer(scene_database& db, const instance_set& set, culling_mode mode) {
        auto r = std::make_unique<renderer>(*b, db);
        r->set_culling(mode);
        r->submit(set);
        auto pass = std::make_unique<default_pass>("world");
        pass->clear_color = {0, 0, 0, 1};
        pass->camera.set_perspective(glm::radians(60.0f), 1.0f, 0.1f, 100.0f);
        r->add_pass(std::move(pass));
        return r;
    }
    static default_pass& world(renderer& r) { return *static_cast<default_pass*>(r.pass(0)); }
};

TEST_P(gpu_culling_test, draws_and_counts_what_cpu_culling_does_frame_after_frame) {
    field f = make_field(600, 3);
    auto cpu = make_renderer(*f.db, *f.set, culling_mode::cpu);
    auto gpu = make_renderer(*f.db, *f.set, culling_mode::gpu);
    // In and out again, so levels change both ways and the hysteresis band holds some.
    const float eye_z[] = {6.0f, 3.0f, 0.0f, -3.0f, -1.5f, 1.0f, 4.0f, 3.9f};
    std::array<std::uint32_t, max_lod_levels> seen{};
    std::uint32_t culled_seen = 0;
    for (std::uint32_t frame = 0; frame < std::size(eye_z); ++frame) {
        f.set->show_levels = frame % 4 != 3;  // and one frame in four the tints
        image_rgba8 images[2];
        for (int k = 0; k < 2; ++k) {
            renderer& r = k == 0 ? *cpu : *gpu;
            world(r).camera.look_at({1.0f, 0.5f, eye_z[frame]}, {1.0f, 0.5f, eye_z[frame] - 10.0f});
            ASSERT_TRUE(r.render().ok());
            auto img = b->read_pixels({});
            ASSERT_TRUE(img.ok()) << img.err().message;
            images[k] = std::move(*img);
        }
        EXPECT_EQ(images[0].pixels, images[1].pixels) << "frame " << frame;
        EXPECT_EQ(gpu->stats().gpu_sets, 1u);
        EXPECT_EQ(cpu->stats().gpu_sets, 0u);
        auto counts = gpu->latest_gpu_counts();
        ASSERT_TRUE(counts.ok()) << counts.err().message;
        ASSERT_TRUE(counts->valid);
        EXPECT_EQ(counts->frame, frame);
        EXPECT_EQ(counts->lod_instances, cpu->stats().lod_instances) << "frame " << frame;
        EXPECT_EQ(counts->culled, cpu->stats().culled_instances) << "frame " << frame;
        EXPECT_EQ(counts->visible() + counts->culled, 600u);
        for (std::uint32_t l = 0; l < max_lod_levels; ++l) seen[l] += counts->lod_instances[l];
        culled_seen += counts->culled;
    }
    // The field is not trivial: every level was drawn and some instances were culled.
    EXPECT_GT(seen[0], 0u);
    EXPECT_GT(seen[1], 0u);
    EXPECT_GT(seen[2], 0u);
    EXPECT_GT(culled_seen, 0u);
    EXPECT_TRUE(errors.empty()) << errors.front();
}

// More kept instances than one invocation can loop over on llvmpipe (which ends a shader's
// loops after 65535 iterations in all): 600,000 small quads in view, drawn and counted as the
// CPU path draws and counts them.
TEST_P(gpu_culling_test, six_hundred_thousand_instances_in_view_draw_as_on_the_cpu) {
    constexpr std::uint32_t n = 600'000;
    field f = make_field(0, 3);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    f.set->reserve(n);
    for (std::uint32_t i = 0; i < n; ++i)
        f.set->add({.position = {unit(rng) * 4.0f - 2.0f, unit(rng) * 4.0f - 2.0f, -4.0f - 8.0f * unit(rng)},
                    .scale = 0.04f + 0.04f * unit(rng),
                    .variant = std::uint8_t(i % 2)});
    f.set->show_levels = true;
    image_rgba8 images[2];
    std::array<std::uint32_t, max_lod_levels> levels[2];
    for (int k = 0; k < 2; ++k) {
        auto r = make_renderer(*f.db, *f.set, k == 0 ? culling_mode::cpu : culling_mode::gpu);
        world(*r).camera.look_at({0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f});
        ASSERT_TRUE(r->render().ok());
        auto img = b->read_pixels({});
        ASSERT_TRUE(img.ok()) << img.err().message;
        images[k] = std::move(*img);
        levels[k] = r->stats().lod_instances;
        if (k == 1) {
            auto counts = r->latest_gpu_counts();
            ASSERT_TRUE(counts.ok() && counts->valid);
            levels[k] = counts->lod_instances;
            EXPECT_EQ(counts->culled, 0u);
        }
    }
    EXPECT_EQ(levels[1], levels[0]);
    EXPECT_EQ(levels[0][0] + levels[0][1] + levels[0][2], n);
    EXPECT_EQ(images[0].pixels, images[1].pixels);
}

// A set that grows past what the device's buffers hold: they are made again, each instance
// keeps the level it drew last, and the new ones pick theirs afresh, as on the CPU path.
TEST_P(gpu_culling_test, a_set_that_grows_keeps_drawing_as_on_the_cpu) {
    field f = make_field(300, 3);
    auto cpu = make_renderer(*f.db, *f.set, culling_mode::cpu);
    auto gpu = make_renderer(*f.db, *f.set, culling_mode::gpu);
    f.set->show_levels = true;
    for (std::uint32_t frame = 0; frame < 4; ++frame) {
        if (frame == 2)
            for (std::uint32_t i = 0; i < 3000; ++i)
                f.set->add({.position = {float(i % 60) * 0.4f - 12.0f, float(i / 60) * 0.4f - 10.0f, -3.0f - 0.01f * float(i)},
                            .scale = 0.3f, .variant = std::uint8_t(i % 2)});
        image_rgba8 images[2];
        for (int k = 0; k < 2; ++k) {
            renderer& r = k == 0 ? *cpu : *gpu;
            world(r).camera.look_at({1.0f, 0.5f, 5.0f - float(frame)}, {1.0f, 0.5f, -5.0f - float(frame)});
            ASSERT_TRUE(r.render().ok());
            auto img = b->read_pixels({});
            ASSERT_TRUE(img.ok()) << img.err().message;
            images[k] = std::move(*img);
        }
        EXPECT_EQ(images[0].pixels, images[1].pixels) << "frame " << frame;
        auto counts = gpu->latest_gpu_counts();
        ASSERT_TRUE(counts.ok() && counts->valid);
        EXPECT_EQ(counts->lod_instances, cpu->stats().lod_instances) << "frame " << frame;
    }
    EXPECT_TRUE(errors.empty()) << errors.front();
}

// The renderer's own counts of GPU-culled sets come frame_latency() + 1 frames late, without
// waiting: the frame they are of says so.
TEST_P(gpu_culling_test, counts_in_the_frame_stats_are_those_of_a_frame_known_done) {
    field f = make_field(200, 3);
    auto gpu = make_renderer(*f.db, *f.set, culling_mode::gpu);
    world(*gpu).camera.look_at({1.0f, 0.5f, 4.0f}, {1.0f, 0.5f, -6.0f});
    const std::uint64_t lag = std::uint64_t(b->frame_latency()) + 1;
    for (std::uint64_t frame = 0; frame < lag + 3; ++frame) {
        ASSERT_TRUE(gpu->render().ok());
        const frame_stats& s = gpu->stats();
        if (frame < lag) {
            EXPECT_EQ(s.visible_instances, 0u) << "frame " << frame;
        } else {
            EXPECT_EQ(s.gpu_counts_frame, frame - lag);
            EXPECT_EQ(s.visible_instances + s.culled_instances, 200u);
            EXPECT_GT(s.visible_instances, 0u);
        }
    }
}

// The commands a frame records do not depend on how many instances the set has.
TEST_P(gpu_culling_test, a_frame_records_the_same_commands_for_any_instance_count) {
    std::vector<std::uint64_t> counts;
    for (std::uint32_t n : {100u, 5000u}) {
        field f = make_field(n, 3);
        auto gpu = make_renderer(*f.db, *f.set, culling_mode::gpu);
        world(*gpu).camera.look_at({1.0f, 0.5f, 4.0f}, {1.0f, 0.5f, -6.0f});
        ASSERT_TRUE(gpu->render().ok());  // the first frame uploads the arrays
        ASSERT_TRUE(gpu->render().ok());
        std::uint64_t commands = 0;
        for (std::uint32_t c : gpu->last_stream().counts().commands) commands += c;
        counts.push_back(commands);
        EXPECT_EQ(gpu->last_stream().counts().of(command_type::update_buffer), 1u) << "the parameters only";
        ASSERT_TRUE(b->finish().ok());
    }
    EXPECT_EQ(counts[0], counts[1]);
}

// A set placed in device memory (renderer::place_on_device) and moved every frame, whole from
// the last frame's state or in place: GPU culling reads each frame's region where the writer left
// it, uploads none of it (the frame's one update_buffer is the culling's parameters), and draws
// what CPU culling draws from the same set.
TEST_P(gpu_culling_test, a_moving_set_in_device_memory_is_read_in_place_and_draws_as_on_the_cpu) {
    field f = make_field(600, 3);
    auto cpu = make_renderer(*f.db, *f.set, culling_mode::cpu);
    auto gpu = make_renderer(*f.db, *f.set, culling_mode::gpu);
    ASSERT_TRUE(gpu->place_on_device(*f.set).ok());
    ASSERT_TRUE(f.set->placed());
    std::array<std::uint32_t, max_lod_levels> seen{};
    for (std::uint32_t frame = 0; frame < 10; ++frame) {
        f.set->show_levels = frame % 4 != 3;
        if (frame % 3 == 2) {
            for (std::uint32_t& t : f.set->tints()) t ^= 0x00ff00ffu;  // in place
            for (glm::quat& q : f.set->rotations()) q = glm::normalize(q * glm::angleAxis(0.3f, glm::vec3(0, 0, 1)));
        } else {
            const rewrite<glm::vec3> p = f.set->rewrite_positions();
            for (std::size_t i = 0; i < p.next.size(); ++i)
                p.next[i] = p.last[i] + glm::vec3(i % 2 ? 0.4f : -0.3f, 0.2f, i % 3 ? 0.5f : -0.5f);
        }
        image_rgba8 images[2];
        for (int k = 0; k < 2; ++k) {
            renderer& r = k == 0 ? *cpu : *gpu;
            world(r).camera.look_at({1.0f, 0.5f, 4.0f - float(frame)}, {1.0f, 0.5f, -6.0f - float(frame)});
            ASSERT_TRUE(r.render().ok());
            auto img = b->read_pixels({});
            ASSERT_TRUE(img.ok()) << img.err().message;
            images[k] = std::move(*img);
        }
        EXPECT_EQ(images[0].pixels, images[1].pixels) << "frame " << frame;
        EXPECT_EQ(gpu->last_stream().counts().of(command_type::update_buffer), 1u) << "frame " << frame << ": the parameters only";
        auto counts = gpu->latest_gpu_counts();
        ASSERT_TRUE(counts.ok() && counts->valid);
        EXPECT_EQ(counts->lod_instances, cpu->stats().lod_instances) << "frame " << frame;
        EXPECT_EQ(counts->culled, cpu->stats().culled_instances) << "frame " << frame;
        for (std::uint32_t l = 0; l < max_lod_levels; ++l) seen[l] += counts->lod_instances[l];
    }
    EXPECT_GT(seen[0], 0u);
    EXPECT_GT(seen[1] + seen[2], 0u);
    gpu.reset();  // the set goes back into its own memory, as it stood
    EXPECT_FALSE(f.set->placed());
    ASSERT_TRUE(cpu->render().ok());
    EXPECT_TRUE(errors.empty()) << errors.front();
}

// A set whose jobs are translucent is sorted back to front on the CPU, GPU culling or not.
TEST_P(gpu_culling_test, translucent_sets_stay_on_the_cpu) {
    field f = make_field(100, 1, blend_mode::alpha);
    EXPECT_FALSE(gpu_culling::refusal(f.set.get(), material_context::bit(material_context::world)).empty());
    auto gpu = make_renderer(*f.db, *f.set, culling_mode::gpu);
    world(*gpu).camera.look_at({1.0f, 0.5f, 4.0f}, {1.0f, 0.5f, -6.0f});
    ASSERT_TRUE(gpu->render().ok());
    EXPECT_EQ(gpu->stats().gpu_sets, 0u);
    EXPECT_GT(gpu->stats().visible_instances, 0u);
}

// Occlusion culling: a wall (a quad in the renderer's own list, GPU-culled as well) hides the left part of the field. With
// occlusion on, each frame's image is the one without it and the CPU's, to the bit, while the
// camera moves across (what was hidden comes into view and nothing pops), and the device counts
// instances hidden behind the wall, never more than lie behind it.
TEST_P(gpu_culling_test, occlusion_culling_hides_what_lies_behind_a_wall_and_leaves_the_image_as_it_was) {
    field f = make_field(600, 3);
    const mesh_data wall_quad = quad_mesh("wall");
    const pipeline_handle flat = kit->pipeline({.name = "test.wall", .program = "flat_color", .format = interleaved_format(wall_quad),
                                                .cull = cull_mode::none, .depth_test = true, .depth_write = true});
    auto wall_material = f.db->add_material({.name = "wall", .passes = {{flat, color({0.2f, 0.3f, 0.9f, 1})}}});
    ASSERT_TRUE(wall_material.ok());
    auto wall_mesh = f.db->add_mesh(wall_quad, std::span(&*wall_material, 1));
    ASSERT_TRUE(wall_mesh.ok()) << wall_mesh.err().message;
    constexpr float wall_z = -10.03f;  // between two quads' depths
    const instance wall(*wall_mesh, glm::translate(glm::mat4(1.0f), {-7.0f, 0.5f, wall_z}) *
                                        glm::scale(glm::mat4(1.0f), {14.0f, 40.0f, 1.0f}));
    std::uint32_t behind = 0;
    for (const glm::vec3& p : f.set->positions()) behind += p.z < wall_z ? 1 : 0;
    std::unique_ptr<renderer> renderers[3];
    for (int k = 0; k < 3; ++k) {
        renderers[k] = make_renderer(*f.db, *f.set, k == 0 ? culling_mode::cpu : culling_mode::gpu);
        renderers[k]->set_occlusion(k == 2);
        ASSERT_TRUE(renderers[k]->submit(wall));
    }
    renderer& occluding = *renderers[2];
    std::uint32_t hidden_frames = 0;
    const float eye_x[] = {-3.0f, -3.0f, -1.5f, 0.0f, 1.5f, 3.0f, 1.0f};
    for (std::uint32_t frame = 0; frame < std::size(eye_x); ++frame) {
        image_rgba8 images[3];
        for (int k = 0; k < 3; ++k) {
            renderer& r = *renderers[k];
            world(r).camera.look_at({eye_x[frame], 0.5f, 6.0f}, {eye_x[frame], 0.5f, -4.0f});
            ASSERT_TRUE(r.render().ok());
            auto img = b->read_pixels({});
            ASSERT_TRUE(img.ok()) << img.err().message;
            images[k] = std::move(*img);
        }
        EXPECT_EQ(images[0].pixels, images[1].pixels) << "frame " << frame;
        EXPECT_EQ(images[1].pixels, images[2].pixels) << "frame " << frame;
        auto counts = occluding.latest_gpu_counts();
        ASSERT_TRUE(counts.ok()) << counts.err().message;
        ASSERT_TRUE(counts->valid);
        EXPECT_EQ(counts->culled, renderers[0]->stats().culled_instances) << "frame " << frame;
        EXPECT_EQ(counts->visible() + counts->culled + counts->occluded, 601u) << "frame " << frame;  // and the wall
        EXPECT_LE(counts->occluded, behind) << "frame " << frame;
        if (frame < 2) {
            // Frame 0 saw nothing before, the wall included (its list is culled on the GPU too):
            // all is drawn late, nothing hidden, all marked visible; so frame 1 draws all early,
            // and only marks what the wall hides.
            EXPECT_EQ(counts->occluded, 0u) << "frame " << frame;
        } else if (counts->occluded > behind / 8) {
            ++hidden_frames;
        }
    }
    EXPECT_EQ(hidden_frames, std::size(eye_x) - 2) << "from the third frame on, the wall hides a good part of the field";
    EXPECT_TRUE(errors.empty()) << errors.front();
}

INSTANTIATE_TEST_SUITE_P(backends, gpu_culling_test, ::testing::ValuesIn(headless_cases()),
                         [](const auto& info) { return info.param.label(); });

}  // namespace
}  // namespace pace::test
