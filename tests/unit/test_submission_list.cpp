#include <gtest/gtest.h>

#include "pace/frame/sort_key.hpp"
#include "test_helpers.hpp"

namespace pace {
namespace {

TEST(submission_list, instance_emits_one_job_per_submesh_with_world_sphere) {
    test::world w;
    const material_handle a = w.make_material("a"), b = w.make_material("b");
    const mesh_handle m = w.make_mesh({a, b, a});
    submission_list list;
    ASSERT_TRUE(list.submit(w.db, instance(m, test::at(3, 4, 5))));
    ASSERT_EQ(list.jobs().size(), 3u);
    EXPECT_EQ(list.transform_count(), 1u);
    EXPECT_EQ(list.jobs()[1].material, b);
    EXPECT_EQ(list.jobs()[2].submesh, 2u);
    EXPECT_FLOAT_EQ(list.sphere_x()[0], 3.0f);
    EXPECT_FLOAT_EQ(list.sphere_z()[0], 5.0f);
    EXPECT_TRUE(list.grouped());
}

TEST(submission_list, material_override_replaces_every_submesh_material) {
    test::world w;
    const material_handle a = w.make_material("a"), b = w.make_material("b"), o = w.make_material("o");
    const mesh_handle m = w.make_mesh({a, b});
    submission_list list;
    list.submit(w.db, instance(m, glm::mat4(1.0f), o));
    EXPECT_EQ(list.jobs()[0].material, o);
    EXPECT_EQ(list.jobs()[1].material, o);
    EXPECT_EQ(list.jobs()[1].material_key, w.db.get(o)->sort_id);
}

TEST(submission_list, nested_list_appends_its_jobs_with_remapped_transforms) {
    test::world w;
    const mesh_handle m = w.make_mesh({w.make_material("a"), w.make_material("b")});
    submission_list inner;
    inner.submit(w.db, instance(m, test::at(1, 0, 0)));
    inner.submit(w.db, instance(m, test::at(2, 0, 0)));
    submission_list outer;
    outer.submit(w.db, instance(m, test::at(0, 0, 0)));
    outer.submit(w.db, inner);
    ASSERT_EQ(outer.transform_count(), 3u);
    ASSERT_EQ(outer.jobs().size(), 6u);
    EXPECT_EQ(outer.jobs()[2].transform, 1u);
    EXPECT_EQ(outer.jobs()[5].transform, 2u);
    EXPECT_FLOAT_EQ(to_matrix(outer.records()[2])[3].x, 2.0f);
    EXPECT_TRUE(outer.grouped());
}

TEST(submission_list, precompiled_list_is_sorted_by_key_and_frozen) {
    test::log_capture logs;
    test::world w;
    const material_handle glass = w.make_material("glass", true);
    const material_handle a = w.make_material("a"), b = w.make_material("b");
    const mesh_handle m = w.make_mesh({b, glass, a});
    submission_list list;
    list.submit(w.db, instance(m, test::at(0, 0, 0)));
    list.submit(w.db, instance(m, test::at(1, 0, 0)));
    list.precompile(3);
    ASSERT_TRUE(list.precompiled());
    std::vector<material_handle> order;
    for (const render_job& j : list.jobs()) {
        order.push_back(j.material);
        EXPECT_EQ(sort_key::decode(j.key).pass, 3);
    }
    EXPECT_EQ(order, (std::vector<material_handle>{a, a, b, b, glass, glass}));
    EXPECT_EQ(list.jobs()[0].transform, 0u);  // stable: submission order within a material
    EXPECT_EQ(list.jobs()[1].transform, 1u);
    EXPECT_FALSE(list.submit(w.db, instance(m, glm::mat4(1.0f))));
    EXPECT_TRUE(logs.saw(log_code::invalid_argument));
    list.clear();
    EXPECT_TRUE(list.submit(w.db, instance(m, glm::mat4(1.0f))));
}

TEST(submission_list, precompiled_list_nests_into_another) {
    test::world w;
    const material_handle b = w.make_material("b");  // sort id 0
    const material_handle a = w.make_material("a");  // sort id 1
    const mesh_handle m = w.make_mesh({a, b});
    submission_list pre;
    pre.submit(w.db, instance(m, test::at(5, 0, 0)));
    pre.precompile();
    submission_list outer;
    outer.submit(w.db, instance(m, test::at(0, 0, 0)));
    outer.submit(w.db, pre);
    ASSERT_EQ(outer.jobs().size(), 4u);
    EXPECT_EQ(outer.jobs()[2].transform, 1u);
    EXPECT_EQ(outer.jobs()[2].submesh, 1u);  // pre-sorted order kept: "b" (sort id 0) first
    EXPECT_EQ(outer.jobs()[3].submesh, 0u);
}

}  // namespace
}  // namespace pace
