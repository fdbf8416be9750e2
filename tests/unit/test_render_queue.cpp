#include <gtest/gtest.h>

#include <random>

#include "pace/passes/default_pass.hpp"
#include "pace/frame/sort_key.hpp"
#include "test_helpers.hpp"

namespace pace {
namespace {

struct queue_fixture : ::testing::Test {
    test::world w;
    submission_list list;
    profiler prof;
    render_queue queue;
    command_stream stream;
    std::vector<const submission_list*> lists{&list};

    frame_context context() {
        frame_context ctx{w.db, lists, {}, stream, prof};
        ctx.instance_buffer = *w.b->create_buffer({.name = "inst", .kind = buffer_kind::instance,
                                                   .usage = buffer_usage::dynamic_discardable, .size = 1 << 16});
        ctx.target_width = 64;
        ctx.target_height = 64;
        return ctx;
    }
    void run() {
        queue.begin(0, test::forward_camera());
        queue.insert_visible(list, 0, prof);
        queue.sort(prof);
        frame_context ctx = context();
        queue.encode_instances(ctx);
        stream.begin_pass({});
        queue.encode_draws(ctx);
        stream.end_pass({});
    }
};

TEST_F(queue_fixture, equal_material_mesh_submesh_runs_merge_into_one_instanced_draw) {
    const material_handle a = w.make_material("a"), b = w.make_material("b");
    const mesh_handle m = w.make_mesh({a, b});
    for (int i = 0; i < 5; ++i) list.submit(w.db, instance(m, test::at(0, 0, -5.0f - float(i))));
    run();
    EXPECT_EQ(stream.counts().draws, 2u);        // one per submesh material
    EXPECT_EQ(stream.counts().instances, 10u);
    EXPECT_EQ(queue.stats().batches, 2u);
}

TEST_F(queue_fixture, encoder_drops_redundant_binds) {
    const material_handle a = w.make_material("a"), b = w.make_material("b");
    const mesh_handle m = w.make_mesh({a, b});
    list.submit(w.db, instance(m, test::at(0, 0, -5)));
    run();
    // Batch 1 binds pipeline, vertex and index buffer, parameters; batch 2 only new parameters.
    EXPECT_EQ(stream.counts().of(command_type::bind_pipeline), 1u);
    EXPECT_EQ(stream.counts().of(command_type::bind_vertex_buffer), 1u);
    EXPECT_EQ(stream.counts().of(command_type::bind_index_buffer), 1u);
    EXPECT_EQ(stream.counts().of(command_type::bind_parameters), 2u);
    EXPECT_EQ(queue.stats().binds_skipped, 3u);
}

TEST_F(queue_fixture, culled_instances_produce_no_jobs) {
    const mesh_handle m = w.make_mesh({w.make_material("a")});
    list.submit(w.db, instance(m, test::at(0, 0, -5)));
    list.submit(w.db, instance(m, test::at(0, 0, 5)));     // behind
    list.submit(w.db, instance(m, test::at(50, 0, -5)));   // far right
    run();
    EXPECT_EQ(queue.stats().visible_transforms, 1u);
    EXPECT_EQ(stream.counts().instances, 1u);
}

TEST_F(queue_fixture, opaque_sorted_by_material_then_front_to_back_translucent_last_back_to_front) {
    const material_handle glass = w.make_material("glass", true);  // sort id 0, but translucent
    const material_handle a = w.make_material("a");                // sort id 1
    const material_handle b = w.make_material("b");                // sort id 2
    const mesh_handle mg = w.make_mesh({glass}), ma = w.make_mesh({a}), mb = w.make_mesh({b});
    list.submit(w.db, instance(mb, test::at(0, 0, -2)));   // 0
    list.submit(w.db, instance(mg, test::at(0, 0, -3)));   // 1
    list.submit(w.db, instance(ma, test::at(0, 0, -9)));   // 2
    list.submit(w.db, instance(mg, test::at(0, 0, -8)));   // 3
    list.submit(w.db, instance(ma, test::at(0, 0, -4)));   // 4
    run();
    std::vector<std::uint32_t> order;
    for (auto ref : queue.sorted_jobs()) order.push_back(list.jobs()[ref.job].transform);
    // a near (4), a far (2), b (0), then glass far (3) before glass near (1).
    EXPECT_EQ(order, (std::vector<std::uint32_t>{4, 2, 0, 3, 1}));
}

TEST_F(queue_fixture, equal_keys_keep_submission_order) {
    const mesh_handle m = w.make_mesh({w.make_material("a")});
    // Same material, same distance: the keys are equal.
    for (int i = 0; i < 8; ++i) {
        const float angle = glm::radians(5.0f * float(i));
        list.submit(w.db, instance(m, test::at(10.0f * std::sin(angle), 0, -10.0f * std::cos(angle))));
    }
    run();
    std::vector<std::uint32_t> order;
    for (auto ref : queue.sorted_jobs()) order.push_back(ref.job);
    EXPECT_EQ(order, (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5, 6, 7}));
}

TEST_F(queue_fixture, multi_pass_material_draws_its_instances_once_per_pass) {
    const material_handle two = w.make_material("two", false, 2);
    const mesh_handle m = w.make_mesh({two});
    for (int i = 0; i < 3; ++i) list.submit(w.db, instance(m, test::at(0, 0, -5.0f - float(i))));
    run();
    EXPECT_EQ(stream.counts().draws, 2u);
    EXPECT_EQ(stream.counts().instances, 6u);
    EXPECT_EQ(stream.counts().of(command_type::bind_parameters), 2u);
    EXPECT_EQ(stream.counts().of(command_type::update_buffer), 1u);  // instances written once
}

TEST_F(queue_fixture, instance_data_holds_transforms_in_sorted_order) {
    const mesh_handle m = w.make_mesh({w.make_material("a")});
    list.submit(w.db, instance(m, test::at(1, 0, -9)));
    list.submit(w.db, instance(m, test::at(2, 0, -3)));
    run();
    std::vector<float> xs;
    dispatch(stream, [&](const auto& c) {
        if constexpr (std::is_same_v<std::decay_t<decltype(c)>, update_buffer_cmd>) {
            const auto bytes = stream.data(c.data);
            ASSERT_EQ(bytes.size(), 2 * instance_stride);
            for (int i = 0; i < 2; ++i) {
                instance_record t;
                std::memcpy(&t, bytes.data() + i * sizeof t, sizeof t);
                xs.push_back(t.rows[0].w);
                EXPECT_EQ(t.tint, white_tint);
            }
        }
    });
    EXPECT_EQ(xs, (std::vector<float>{2.0f, 1.0f}));  // nearer first
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> draws_of(const command_stream& s) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> out;  // (first_instance, instance_count)
    dispatch(s, [&](const auto& c) {
        if constexpr (std::is_same_v<std::decay_t<decltype(c)>, draw_indexed_cmd>)
            out.emplace_back(c.first_instance, c.instance_count);
    });
    return out;
}

std::size_t instance_bytes(const command_stream& s) {
    std::size_t bytes = 0;
    dispatch(s, [&](const auto& c) {
        if constexpr (std::is_same_v<std::decay_t<decltype(c)>, update_buffer_cmd>) bytes += c.data.size;
    });
    return bytes;
}

TEST_F(queue_fixture, submeshes_of_the_same_instances_share_one_instance_range) {
    const material_handle a = w.make_material("a"), b = w.make_material("b"), c = w.make_material("c");
    const mesh_handle m = w.make_mesh({a, b, c});
    for (int i = 0; i < 4; ++i) list.submit(w.db, instance(m, test::at(float(i) - 1.5f, 0, -6.0f - float(i))));
    run();
    using draw = std::pair<std::uint32_t, std::uint32_t>;
    EXPECT_EQ(draws_of(stream), (std::vector<draw>{{0, 4}, {0, 4}, {0, 4}}));
    EXPECT_EQ(instance_bytes(stream), 4 * instance_stride);
    EXPECT_EQ(queue.stats().instances_written, 4u);
    EXPECT_EQ(queue.instance_count(), 4u);
}

TEST_F(queue_fixture, batches_with_different_instances_get_their_own_ranges) {
    const material_handle a = w.make_material("a"), b = w.make_material("b"), o = w.make_material("o");
    const mesh_handle m = w.make_mesh({a, b});
    list.submit(w.db, instance(m, test::at(0, 0, -5)));
    list.submit(w.db, instance(m, test::at(1, 0, -6), o));  // both submeshes drawn with o
    list.submit(w.db, instance(m, test::at(2, 0, -7)));
    run();
    // a: {0, 2}; b: {0, 2} shares a's range; o: its two submeshes are separate batches of one instance,
    // the second sharing the first's range.
    using draw = std::pair<std::uint32_t, std::uint32_t>;
    EXPECT_EQ(draws_of(stream), (std::vector<draw>{{0, 2}, {0, 2}, {2, 1}, {2, 1}}));
    EXPECT_EQ(queue.stats().instances_written, 3u);
    EXPECT_EQ(instance_bytes(stream), 3 * instance_stride);
}

// What the queue must give: every visible job keyed by (pass, material, depth) and sorted by key,
// equal keys in submission order (list, transform, the transform's jobs in order).
std::vector<render_queue::job_ref> reference_order(const std::vector<const submission_list*>& lists, const camera& cam) {
    struct keyed {
        std::uint64_t key;
        std::uint32_t list, transform, slot, job;
    };
    std::vector<keyed> all;
    const frustum f = cam.get_frustum();
    for (std::uint32_t l = 0; l < lists.size(); ++l) {
        const submission_list& list = *lists[l];
        std::vector<std::uint32_t> slot(list.transform_count(), 0);
        for (std::uint32_t k = 0; k < list.jobs().size(); ++k) {
            const render_job& j = list.jobs()[k];
            const std::uint32_t t = j.transform;
            const glm::vec3 c{list.sphere_x()[t], list.sphere_y()[t], list.sphere_z()[t]};
            const std::uint32_t s = slot[t]++;
            if (!f.intersects({c, list.sphere_r()[t]})) continue;
            const std::uint32_t depth = sort_key::quantize_depth(glm::length(c - cam.position()) / cam.far_plane());
            all.push_back({sort_key::encode(0, j.translucent, j.material_key, depth, sort_key::geometry_of(j.mesh.index, j.submesh)), l, t, s, k});
        }
    }
    std::sort(all.begin(), all.end(), [](const keyed& a, const keyed& b) {
        return std::tie(a.key, a.list, a.transform, a.slot) < std::tie(b.key, b.list, b.transform, b.slot);
    });
    std::vector<render_queue::job_ref> out;
    for (const keyed& k : all) out.push_back({k.list, k.job});
    return out;
}

TEST_F(queue_fixture, sorting_one_entry_per_transform_gives_the_order_of_a_sort_of_every_job) {
    // Meshes of one to three submeshes, some materials translucent, overrides on some instances,
    // two lists, a list made ungrouped by nesting, and ties in depth: every path of the queue.
    std::mt19937 rng(5);
    std::vector<material_handle> mats;
    const char* names[] = {"m0", "m1", "m2", "m3", "m4", "m5"};
    for (int i = 0; i < 6; ++i) mats.push_back(w.make_material(names[i], i == 4 || i == 5));
    const std::vector<mesh_handle> meshes = {w.make_mesh({mats[0], mats[1], mats[2]}), w.make_mesh({mats[1]}),
                                             w.make_mesh({mats[4], mats[0]}), w.make_mesh({mats[3], mats[3]})};
    submission_list second, nested_source;
    auto place = [&](submission_list& into, int count) {
        std::uniform_int_distribution<int> pick(0, 3), coord(-20, 20), override_pick(0, 9);
        for (int i = 0; i < count; ++i) {
            const glm::mat4 t = test::at(float(coord(rng)), float(coord(rng)) * 0.25f, -float(std::abs(coord(rng))) - 1.0f);
            const int o = override_pick(rng);
            into.submit(w.db, instance(meshes[std::size_t(pick(rng))], t, o == 0 ? mats[5] : o == 1 ? mats[2] : material_handle{}));
        }
    };
    place(list, 3000);
    place(second, 2000);
    place(nested_source, 500);
    nested_source.precompile();
    second.submit(w.db, nested_source);  // jobs in key order now: the list is no longer grouped
    ASSERT_FALSE(second.grouped());
    lists = {&list, &second};
    for (const camera& cam : {test::forward_camera(), test::forward_camera(8.0f)}) {
        queue.begin(0, cam);
        queue.insert_visible(list, 0, prof);
        queue.insert_visible(second, 1, prof);
        queue.sort(prof);
        const std::vector<render_queue::job_ref> got = queue.sorted_jobs(), want = reference_order(lists, cam);
        ASSERT_EQ(got.size(), want.size());
        for (std::size_t i = 0; i < got.size(); ++i) {
            ASSERT_EQ(got[i].list, want[i].list) << i;
            ASSERT_EQ(got[i].job, want[i].job) << i;
        }
        EXPECT_GT(queue.stats().jobs, 1000u);
        EXPECT_EQ(queue.stats().jobs, got.size());
        EXPECT_LT(queue.stats().sort_entries, got.size());  // one word per transform, not per job
    }
}

TEST_F(queue_fixture, more_groups_than_the_order_word_holds_give_the_same_order) {
    // 300 meshes over three shared materials: 300 job groups, past the 256 the order word sorts
    // by, so the queue partitions by group after the sort, and merges groups per material.
    std::mt19937 rng(9);
    const material_handle mats[] = {w.make_material("a"), w.make_material("b"), w.make_material("c")};
    std::vector<mesh_handle> meshes;
    for (int i = 0; i < 300; ++i) meshes.push_back(w.make_mesh({mats[i % 3], mats[(i + 1) % 3]}));
    std::uniform_int_distribution<int> pick(0, 299), coord(-20, 20);
    for (int i = 0; i < 4000; ++i)
        list.submit(w.db, instance(meshes[std::size_t(pick(rng))],
                                   test::at(float(coord(rng)), float(coord(rng)) * 0.25f, -float(std::abs(coord(rng))) - 1.0f)));
    const camera cam = test::forward_camera();
    queue.begin(0, cam);
    queue.insert_visible(list, 0, prof);
    queue.sort(prof);
    const std::vector<render_queue::job_ref> got = queue.sorted_jobs(), want = reference_order(lists, cam);
    ASSERT_EQ(got.size(), want.size());
    ASSERT_GT(got.size(), 1000u);
    for (std::size_t i = 0; i < got.size(); ++i) ASSERT_EQ(got[i].job, want[i].job) << i;
}

TEST_F(queue_fixture, a_list_is_culled_flat_when_it_changed_and_through_its_grid_once_it_stays) {
    const mesh_handle m = w.make_mesh({w.make_material("a")});
    for (int i = 0; i < 100; ++i)
        for (int k = 0; k < 100; ++k) list.submit(w.db, instance(m, test::at(float(i) - 50.0f, 0, -float(k) - 1.0f)));
    auto cull = [&] {
        queue.begin(0, test::forward_camera(60.0f));
        queue.insert_visible(list, 0, prof);
        return queue.stats();
    };
    const queue_stats first = cull();  // new to this queue: every sphere tested
    EXPECT_EQ(first.spheres_tested, 10'000u);
    EXPECT_EQ(first.cells_outside + first.cells_inside + first.cells_straddling, 0u);
    const queue_stats second = cull();  // unchanged: the grid decides most spheres by their cell
    EXPECT_GT(second.cells_outside, 0u);
    EXPECT_GT(second.cells_inside, 0u);
    EXPECT_LT(second.spheres_tested, 10'000u);
    EXPECT_EQ(second.visible_transforms, first.visible_transforms);
    list.submit(w.db, instance(m, test::at(0, 0, -3)));  // changed: flat again
    EXPECT_EQ(cull().spheres_tested, 10'001u);
}

TEST_F(queue_fixture, a_precompiled_list_keeps_its_stored_order_first_in_its_material) {
    const material_handle a = w.make_material("a");
    const mesh_handle m = w.make_mesh({a});
    submission_list pre;
    for (int i = 0; i < 4; ++i) pre.submit(w.db, instance(m, test::at(0, 0, -2.0f - 3.0f * float(i))));  // near to far
    pre.submit(w.db, instance(m, test::at(0, 0, 50)));                                                   // behind: culled
    pre.submit(w.db, instance(m, test::at(0, 0, -1.5f)));                                                // nearest
    pre.precompile();
    list.submit(w.db, instance(m, test::at(0, 0, -4)));
    list.submit(w.db, instance(m, test::at(0, 0, -3)));
    queue.begin(0, test::forward_camera());
    queue.insert_visible(list, 0, prof);
    queue.insert_visible(pre, 1, prof);
    queue.sort(prof);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> order;  // (list, transform)
    for (auto ref : queue.sorted_jobs())
        order.emplace_back(ref.list, (ref.list == 0 ? list : pre).jobs()[ref.job].transform);
    // The stored order (submission order: no depth sort), then the frame's jobs front to back.
    using p = std::pair<std::uint32_t, std::uint32_t>;
    EXPECT_EQ(order, (std::vector<p>{{1, 0}, {1, 1}, {1, 2}, {1, 3}, {1, 5}, {0, 1}, {0, 0}}));
    EXPECT_EQ(queue.stats().sort_entries, 2u);  // only the frame's own transforms are sorted
    EXPECT_EQ(queue.stats().batches + 1, 1u);   // counted when encoded
}

}  // namespace
}  // namespace pace

namespace pace {
namespace {

TEST_F(queue_fixture, many_batches_split_into_self_contained_ranges) {
    // 200 materials, one instance each: 200 batches make ranges of 64, 64, 64 and 8.
    for (int i = 0; i < 200; ++i) {
        const std::string name = std::string("m").append(std::to_string(i));
        const mesh_handle m = w.make_mesh({w.make_material(name.c_str())});
        list.submit(w.db, instance(m, test::at(0, 0, -5.0f - 0.01f * float(i))));
    }
    run();
    EXPECT_EQ(stream.counts().draws, 200u);
    EXPECT_EQ(stream.counts().of(command_type::begin_range), 4u);
    // Each range starts with its marker, then binds the instances and everything it draws with.
    std::vector<command_type> after_marker;
    std::vector<std::uint32_t> indices, draws_per_range;
    bool next = false;
    dispatch(stream, [&](const auto& c) {
        using C = std::remove_cvref_t<decltype(c)>;
        if (next) after_marker.push_back(C::type), next = false;
        if constexpr (std::is_same_v<C, begin_range_cmd>) {
            indices.push_back(c.index);
            draws_per_range.push_back(0);
            next = true;
        }
        if constexpr (std::is_same_v<C, draw_indexed_cmd>) ++draws_per_range.back();
    });
    EXPECT_EQ(indices, (std::vector<std::uint32_t>{0, 1, 2, 3}));
    EXPECT_EQ(draws_per_range, (std::vector<std::uint32_t>{64, 64, 64, 8}));
    EXPECT_EQ(after_marker, std::vector<command_type>(4, command_type::bind_instances));
    EXPECT_EQ(stream.counts().of(command_type::bind_pipeline), 4u);  // once per range: one pipeline
}

TEST_F(queue_fixture, up_to_64_batches_stay_one_range_without_a_marker) {
    for (int i = 0; i < 64; ++i) {
        const std::string name = std::string("m").append(std::to_string(i));
        const mesh_handle m = w.make_mesh({w.make_material(name.c_str())});
        list.submit(w.db, instance(m, test::at(0, 0, -5.0f - 0.01f * float(i))));
    }
    run();
    EXPECT_EQ(stream.counts().draws, 64u);
    EXPECT_EQ(stream.counts().of(command_type::begin_range), 0u);
}

}  // namespace
}  // namespace pace
