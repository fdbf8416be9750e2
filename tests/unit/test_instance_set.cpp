// Instance sets: stable ids over swap-remove, models checked on creation, LOD levels with their
// hysteresis, and the queue drawing a set straight from its arrays.
#include <gtest/gtest.h>

#include <cstring>
#include <initializer_list>
#include <map>
#include <string>

#include "pace/frame/instance_set.hpp"
#include "pace/frame/render_queue.hpp"
#include "test_helpers.hpp"

namespace pace {
namespace {

struct set_fixture : ::testing::Test {
    test::world w;
    material_handle a = w.make_material("a"), b = w.make_material("b"), c = w.make_material("c");
    mesh_handle level0 = w.make_mesh({a}), level1 = w.make_mesh({b}), level2 = w.make_mesh({c});

    instance_set make(crowd_model model) {
        auto s = instance_set::create(w.db, model);
        EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.err().message);
        return std::move(*s);
    }
    crowd_model three_levels() { return {.levels = {{level0, 20.0f}, {level1, 5.0f}, {level2, 0.0f}}}; }
};

TEST_F(set_fixture, ids_stay_valid_across_swap_removes_and_removed_ids_are_refused) {
    instance_set set = make({.levels = {{level0}}});
    std::vector<instance_id> ids;
    for (int i = 0; i < 5; ++i) ids.push_back(set.add({.position = {float(i), 0, 0}}));
    ASSERT_TRUE(set.remove(ids[1]).ok());
    EXPECT_EQ(set.size(), 4u);
    // The last instance moved into the gap; its id finds it there.
    EXPECT_EQ(*set.index_of(ids[4]), 1u);
    EXPECT_EQ(set.positions()[1].x, 4.0f);
    EXPECT_EQ(set.id_at(1), ids[4]);
    for (int i : {0, 2, 3}) EXPECT_EQ(set.positions()[*set.index_of(ids[i])].x, float(i));
    auto gone = set.index_of(ids[1]);
    ASSERT_FALSE(gone.ok());
    EXPECT_EQ(gone.err().code, log_code::stale_handle);
    EXPECT_NE(gone.err().message.find("was removed"), std::string::npos) << gone.err().message;
    EXPECT_FALSE(set.remove(ids[1]).ok());
    // A new instance may reuse the slot, never the id.
    const instance_id again = set.add({});
    EXPECT_EQ(again.index, ids[1].index);
    EXPECT_NE(again, ids[1]);
    EXPECT_FALSE(set.index_of(ids[1]).ok());
    EXPECT_FALSE(set.index_of(instance_id{99, 1}).ok());
}

// What a copy of the arrays elsewhere (GPU culling's) goes by: the version moves with every
// change and every writable span taken, not with reads; reorders move when instances change places.
TEST_F(set_fixture, the_version_moves_with_every_change_and_reorders_with_every_move) {
    instance_set set = make({.levels = {{level0}}});
    const instance_set& seen = set;
    std::uint64_t v = set.version();
    const instance_id first = set.add({});
    set.add({});
    EXPECT_GT(set.version(), v);
    v = set.version();
    (void)seen.positions();
    (void)seen.tints();
    EXPECT_EQ(set.version(), v) << "reads leave it";
    for (int k = 0; k < 6; ++k) {
        switch (k) {
            case 0: set.positions()[0].x = 1.0f; break;
            case 1: set.rotations()[0] = glm::quat(1, 0, 0, 0); break;
            case 2: set.scales()[0] = 2.0f; break;
            case 3: set.tints()[0] = 0; break;
            case 4: set.variants()[0] = 0; break;
            case 5: set.animations()[0].speed = 2.0f; break;
        }
        EXPECT_GT(set.version(), v) << "span " << k;
        v = set.version();
    }
    EXPECT_EQ(set.reorders(), 0u);
    ASSERT_TRUE(set.remove(first).ok());
    EXPECT_GT(set.version(), v);
    EXPECT_EQ(set.reorders(), 1u);
    set.clear();
    EXPECT_EQ(set.reorders(), 2u);
}

TEST_F(set_fixture, a_model_with_thresholds_out_of_order_or_a_dead_mesh_is_refused) {
    auto bad = instance_set::create(w.db, {.levels = {{level0, 5.0f}, {level1, 20.0f}, {level2, 0.0f}}});
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.err().message.find("out of order"), std::string::npos) << bad.err().message;
    auto last = instance_set::create(w.db, {.levels = {{level0, 20.0f}, {level1, 5.0f}}});
    ASSERT_FALSE(last.ok());
    EXPECT_NE(last.err().message.find("last level"), std::string::npos) << last.err().message;
    ASSERT_TRUE(w.db.remove(level2).ok());
    auto gone = instance_set::create(w.db, {.levels = {{level0, 10.0f}, {level2, 0.0f}}});
    ASSERT_FALSE(gone.ok());
    EXPECT_NE(gone.err().message.find("level 1: mesh is not live"), std::string::npos) << gone.err().message;
    EXPECT_FALSE(instance_set::create(w.db, {}).ok());
}

TEST(lod_thresholds, an_instance_at_a_threshold_keeps_its_level_inside_the_band) {
    const float t[] = {20.0f, 5.0f, 0.0f};
    const lod_thresholds th = *lod_thresholds::make(t, 0.1f);
    EXPECT_EQ(th.select(25.0f, no_level), 0);
    EXPECT_EQ(th.select(19.0f, no_level), 1);
    EXPECT_EQ(th.select(1.0f, no_level), 2);
    EXPECT_EQ(th.select(19.0f, 0), 0);    // inside the band below 20: stays fine
    EXPECT_EQ(th.select(17.9f, 0), 1);    // below 18: coarser
    EXPECT_EQ(th.select(21.0f, 1), 1);    // inside the band above 20: stays coarse
    EXPECT_EQ(th.select(22.1f, 1), 0);    // above 22: finer
    EXPECT_EQ(th.select(100.0f, 2), 0);   // far jumps cross several levels
    EXPECT_EQ(th.select(0.5f, 0), 2);
    EXPECT_FALSE(lod_thresholds::make(std::vector<float>{10.0f, 0.0f}, 0.5f).ok());
}

struct set_queue_fixture : set_fixture {
    render_queue queue;
    profiler prof;
    command_stream stream;
    std::vector<std::byte> memory = std::vector<std::byte>(1 << 16);
    camera cam = test::forward_camera();

    // One frame of the sets (set indices in order) through a queue drawing into a 100-pixel-high viewport.
    void run(std::initializer_list<const instance_set*> sets) {
        queue.begin(0, cam, material_context::bit(material_context::world), 100.0f);
        std::uint32_t index = 0;
        for (const instance_set* set : sets) queue.insert_visible(*set, index++, prof);
        queue.sort(prof);
        stream.clear();
        frame_context ctx{w.db, {}, {}, stream, prof};
        ctx.instance_memory = memory;
        queue.encode_instances(ctx);
        queue.encode_draws(ctx);
    }
    void run(const instance_set& set) { run({&set}); }
    instance_record record(std::uint32_t i) const {
        instance_record r;
        std::memcpy(&r, memory.data() + i * instance_stride, instance_stride);
        return r;
    }
};

TEST_F(set_queue_fixture, instances_at_computed_distances_draw_their_computed_levels_one_batch_each) {
    // The quad's sphere has radius sqrt(0.5); at 90 degrees and 100 pixels its projected
    // diameter is 70.7 / distance: level 0 up to 3.54, level 1 up to 14.1, level 2 beyond.
    instance_set set = make(three_levels());
    for (float d : {2.0f, 8.0f, 30.0f, 3.0f, 60.0f}) set.add({.position = {0, 0, -d}, .tint = pack_tint({1, 0.5f, 0, 1})});
    set.add({.position = {0, 0, 5}});  // behind the camera: culled
    run(set);
    const std::span<const std::uint8_t> levels = set.levels_of_pass(0);
    EXPECT_EQ(std::vector<std::uint8_t>(levels.begin(), levels.begin() + 5), (std::vector<std::uint8_t>{0, 1, 2, 0, 2}));
    EXPECT_EQ(queue.stats().visible_transforms, 5u);
    EXPECT_EQ(queue.stats().lod_instances[0], 2u);
    EXPECT_EQ(queue.stats().lod_instances[1], 1u);
    EXPECT_EQ(queue.stats().lod_instances[2], 2u);
    EXPECT_EQ(stream.counts().draws, 3u);  // one batch per level
    EXPECT_EQ(queue.stats().triangles, 5u * 2u);
    // Level 0's batch first (material a), nearest first; every record carries the instance's tint.
    EXPECT_FLOAT_EQ(record(0).rows[2].w, -2.0f);
    EXPECT_FLOAT_EQ(record(1).rows[2].w, -3.0f);
    EXPECT_EQ(record(0).tint, pack_tint({1, 0.5f, 0, 1}));
    const auto jobs = queue.sorted_jobs();
    ASSERT_EQ(jobs.size(), 5u);
    EXPECT_EQ(jobs[0].list, render_queue::set_bit | 0u);
    EXPECT_EQ(jobs[0].job, 0u);
    EXPECT_EQ(jobs[1].job, 3u);
}

// Attachments per variant: a body and a hat (each its own material) on one mesh; variant 0
// wears the hat, variant 1 leaves it out. Each instance draws its variant's submeshes only.
TEST_F(set_queue_fixture, a_variant_leaves_out_the_attachments_it_hides) {
    const material_handle body = w.make_material("body"), hat = w.make_material("hat");
    const mesh_handle dressed = w.make_mesh({body, hat});
    instance_set set = make({.levels = {{dressed}}, .variants = {material_handle{}, material_handle{}}, .hidden = {{}, {hat}}});
    set.lod = false;
    set.add({.position = {0, 0, -2}, .variant = 0});
    set.add({.position = {0.5f, 0, -2}, .variant = 1});
    set.add({.position = {-0.5f, 0, -2}, .variant = 1});
    EXPECT_EQ(set.groups().jobs(set.group_of(0, 0)).size(), 2u);
    ASSERT_EQ(set.groups().jobs(set.group_of(0, 1)).size(), 1u);
    EXPECT_EQ(set.groups().jobs(set.group_of(0, 1))[0].material, body);
    run(set);
    // Three bodies (one batch) and one hat (one batch): four jobs, not six.
    EXPECT_EQ(queue.sorted_jobs().size(), 4u);
    EXPECT_EQ(stream.counts().draws, 2u);
    // More variants' hidden lists than variants is refused.
    auto bad = instance_set::create(w.db, {.levels = {{dressed}}, .hidden = {{}, {hat}}});
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.err().message.find("hidden materials for 2 variants of 1"), std::string::npos) << bad.err().message;
}

// A level drawn in the set's order (lod_level::depth_sorted false, as the crowd's impostor): over
// several culling chunks and two variants, the same instances at the same levels draw with the
// same records as when every level is sorted; the sorted levels keep their depth order, the
// unsorted one is in index order, one batch per (level, variant) either way.
TEST_F(set_queue_fixture, a_level_drawn_in_the_sets_order_draws_the_same_instances_in_index_order) {
    constexpr std::uint32_t n = 50'000;  // three culling chunks, thirteen copy blocks
    const material_handle suit = w.make_material("suit"), coat = w.make_material("coat");
    // Two variants (the impostor level's two in-order groups, whose places the key stage holds in
    // registers) and three (the general case).
    for (const std::uint32_t variants : {2u, 3u}) {
        SCOPED_TRACE(std::to_string(variants) + " variants");
        std::vector<std::uint8_t> variant(n);
        auto fill = [&](instance_set& set) {
            std::uint32_t h = 12345;
            auto next = [&] { return (h = h * 1664525u + 1013904223u) >> 8; };
            for (std::uint32_t i = 0; i < n; ++i) {
                const float x = float(next() % 8000) * 0.01f - 40.0f, z = -1.0f - float(next() % 9000) * 0.01f;
                const std::uint32_t pick = next() % 8;
                variant[i] = std::uint8_t(pick < 2 ? 1 : pick == 2 && variants == 3 ? 2 : 0);
                set.add({.position = {x, 0, z}, .tint = next(), .variant = variant[i]});
            }
        };
        struct drawn {
            std::vector<render_queue::job_ref> jobs;
            std::vector<std::uint8_t> levels;
            std::vector<std::byte> records;
            std::uint32_t draws;
        };
        std::vector<std::byte> big(std::size_t(n) * instance_stride);
        auto draw = [&](bool impostor_sorted) {
            crowd_model model = three_levels();
            model.variants = {material_handle{}, suit};
            if (variants == 3) model.variants.push_back(coat);
            model.levels[2].depth_sorted = impostor_sorted;
            instance_set set = make(model);
            fill(set);
            memory.swap(big);
            run(set);
            memory.swap(big);
            const std::span<const std::uint8_t> levels = set.levels_of_pass(0);
            return drawn{queue.sorted_jobs(), {levels.begin(), levels.end()},
                         {big.begin(), big.begin() + std::ptrdiff_t(queue.instance_count() * instance_stride)},
                         std::uint32_t(stream.counts().draws)};
        };
        const drawn sorted = draw(true), in_order = draw(false);
        EXPECT_EQ(in_order.levels, sorted.levels);
        ASSERT_EQ(in_order.jobs.size(), sorted.jobs.size());
        EXPECT_GT(sorted.jobs.size(), 10'000u);
        EXPECT_EQ(in_order.draws, sorted.draws);
        EXPECT_EQ(sorted.draws, 3u * variants);  // three levels, each variant
        // Job by job: the sorted levels' instances where they were; the impostor level's, of each
        // variant, in index order, each with the record it had.
        auto record_at = [&](const drawn& d, std::size_t k) {
            return std::vector<std::byte>(d.records.begin() + std::ptrdiff_t(k * instance_stride),
                                          d.records.begin() + std::ptrdiff_t((k + 1) * instance_stride));
        };
        std::vector<std::uint32_t> impostor_jobs;
        std::map<std::uint32_t, std::size_t> sorted_position;
        for (std::size_t k = 0; k < sorted.jobs.size(); ++k) sorted_position[sorted.jobs[k].job] = k;
        for (std::size_t k = 0; k < in_order.jobs.size(); ++k) {
            const std::uint32_t i = in_order.jobs[k].job;
            ASSERT_TRUE(sorted_position.count(i)) << i;
            EXPECT_EQ(record_at(in_order, k), record_at(sorted, sorted_position[i])) << i;
            if (in_order.levels[i] != 2) {
                EXPECT_EQ(sorted.jobs[k].job, i) << k;  // before the impostors, in the same place
                continue;
            }
            impostor_jobs.push_back(i);
        }
        // One run per variant, each ascending and of one variant.
        EXPECT_GT(impostor_jobs.size(), 1'000u);
        std::size_t runs = 1;
        for (std::size_t k = 1; k < impostor_jobs.size(); ++k) {
            if (variant[impostor_jobs[k]] != variant[impostor_jobs[k - 1]]) {
                ++runs;
                continue;
            }
            EXPECT_GT(impostor_jobs[k], impostor_jobs[k - 1]) << k;
        }
        EXPECT_EQ(runs, variants);
    }
}

// A set drawn in its own order inserted before another set whose jobs are new queue groups:
// both draw every instance, each in its batch (the first set's sequence knows only the groups
// there were when it was keyed).
TEST_F(set_queue_fixture, a_set_in_its_own_order_and_a_later_set_of_new_groups_both_draw) {
    crowd_model loose_model{.levels = {{level2, 0.0f, {}, false}}};
    instance_set first = make(loose_model);
    const material_handle d = w.make_material("d");
    instance_set second = make({.levels = {{w.make_mesh({d})}}});
    for (float x : {-1.0f, 0.0f, 1.0f}) first.add({.position = {x, 0, -4}});
    for (float x : {-0.5f, 0.5f}) second.add({.position = {x, 0, -3}});
    run({&first, &second});
    EXPECT_EQ(stream.counts().draws, 2u);
    const auto jobs = queue.sorted_jobs();
    ASSERT_EQ(jobs.size(), 5u);
    std::vector<std::uint32_t> of_first, of_second;
    for (const auto& j : jobs) (j.list == (render_queue::set_bit | 0u) ? of_first : of_second).push_back(j.job);
    EXPECT_EQ(of_first, (std::vector<std::uint32_t>{0, 1, 2}));  // in the set's order
    EXPECT_EQ(of_second.size(), 2u);
}

TEST_F(set_queue_fixture, lod_off_draws_level_0_and_show_levels_tints_by_level) {
    instance_set set = make(three_levels());
    for (float d : {2.0f, 8.0f, 30.0f}) set.add({.position = {0, 0, -d}});
    set.lod = false;
    run(set);
    EXPECT_EQ(queue.stats().lod_instances[0], 3u);
    EXPECT_EQ(stream.counts().draws, 1u);
    set.lod = true;
    set.show_levels = true;
    run(set);
    EXPECT_EQ(stream.counts().draws, 3u);
    for (std::uint32_t i = 0; i < 3; ++i) EXPECT_EQ(record(i).tint, instance_set::level_color(i)) << i;
}

TEST_F(set_queue_fixture, an_instance_moving_across_a_threshold_changes_level_only_past_the_band) {
    instance_set set = make(three_levels());
    set.add({});
    // 70.7 / d pixels against the threshold 20 (band 18..22): d = 3.43 gives 20.6 px.
    auto level_at = [&](float d) {
        set.positions()[0] = {0, 0, -d};
        run(set);
        return set.levels_of_pass(0)[0];
    };
    EXPECT_EQ(level_at(3.43f), 0);  // 20.6 px
    EXPECT_EQ(level_at(3.80f), 0);  // 18.6 px: in the band, stays
    EXPECT_EQ(level_at(4.00f), 1);  // 17.7 px: past it
    EXPECT_EQ(level_at(3.43f), 1);  // 20.6 px: in the band, stays
    EXPECT_EQ(level_at(3.10f), 0);  // 22.8 px: past it
}

TEST_F(set_queue_fixture, updates_in_place_are_drawn_without_resubmitting) {
    instance_set set = make({.levels = {{level0}}, .variants = {a, b}});
    for (int i = 0; i < 4; ++i) set.add({.position = {0, 0, -3.0f - float(i)}, .variant = std::uint8_t(i % 2)});
    run(set);
    EXPECT_EQ(stream.counts().draws, 2u);  // one batch per variant
    set.positions()[0].z = -50.0f;
    set.tints()[0] = pack_tint({0, 1, 0, 1});
    set.variants()[1] = 0;
    run(set);
    EXPECT_EQ(stream.counts().draws, 2u);
    // Variant 0 (material a): instances 0 (now far) and 1, 2; the far one last.
    EXPECT_FLOAT_EQ(record(0).rows[2].w, -4.0f);
    EXPECT_FLOAT_EQ(record(1).rows[2].w, -5.0f);
    EXPECT_FLOAT_EQ(record(2).rows[2].w, -50.0f);
    EXPECT_EQ(record(2).tint, pack_tint({0, 1, 0, 1}));
    EXPECT_FLOAT_EQ(record(3).rows[2].w, -6.0f);
}

}  // namespace
}  // namespace pace

namespace pace {
namespace {

// A material whose pipeline reads normals cannot draw a mesh without them: refused when the mesh
// is added, and when an instance set would draw the mesh with it, naming mesh, material and input.
TEST(mesh_fit, a_pipeline_reading_normals_a_mesh_lacks_is_refused_naming_both) {
    test::world w;
    const pipeline_handle lit = *w.b->create_pipeline(
        {.name = "lit", .program = "lambert",
         .format = vertex_format::interleaved({{vertex_semantic::position, vertex_type::float3},
                                               {vertex_semantic::normal, vertex_type::float3}})});
    parameter_block_desc pd{.name = "lit"};
    const material_handle shaded = *w.db.add_material({.name = "shaded", .passes = {{lit, *w.b->create_parameter_block(pd)}}});
    mesh_data flat{.name = "flat_quad"};
    flat.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
    flat.indices = {0, 1, 2};
    flat.submeshes = {{0, 3, 0}};
    auto refused = w.db.add_mesh(flat, std::span(&shaded, 1));
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.err().message.find("mesh 'flat_quad'"), std::string::npos) << refused.err().message;
    EXPECT_NE(refused.err().message.find("material 'shaded'"), std::string::npos) << refused.err().message;
    EXPECT_NE(refused.err().message.find("reads normal, which the mesh does not have"), std::string::npos)
        << refused.err().message;

    const mesh_handle plain = w.make_mesh({w.make_material("plain")});
    auto set = instance_set::create(w.db, {.levels = {{.mesh = plain, .materials = {shaded}}}});
    ASSERT_FALSE(set.ok());
    EXPECT_NE(set.err().message.find("level 0"), std::string::npos) << set.err().message;
    EXPECT_NE(set.err().message.find("normal"), std::string::npos) << set.err().message;
}

}  // namespace
}  // namespace pace
