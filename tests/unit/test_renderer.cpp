#include <gtest/gtest.h>

#include <cstring>
#include <set>

#include "pace/passes/clear_pass.hpp"
#include "pace/passes/default_pass.hpp"
#include "test_helpers.hpp"

namespace pace {
namespace {

std::vector<std::string> pass_labels(const command_stream& s) {
    std::vector<std::string> labels;
    dispatch(s, [&](const auto& c) {
        if constexpr (std::is_same_v<std::decay_t<decltype(c)>, begin_pass_cmd>) labels.emplace_back(s.text(c.label));
    });
    return labels;
}

struct renderer_fixture : ::testing::Test {
    test::world w;
    renderer r{*w.b, w.db, 64, 64};
    mesh_handle m = w.make_mesh({w.make_material("a")});

    default_pass& add_world(const char* name = "world") {
        auto p = std::make_unique<default_pass>(name);
        p->camera = test::forward_camera();
        return static_cast<default_pass&>(r.add_pass(std::move(p)));
    }
};

TEST(renderer, a_size_other_than_the_backends_is_refused_naming_both) {
    test::world w;  // a 64x64 null backend
    renderer wrong(*w.b, w.db, 80, 60);
    const status s = wrong.render();
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.err().message.find("80x60"), std::string::npos) << s.err().message;
    EXPECT_NE(s.err().message.find("64x64"), std::string::npos) << s.err().message;
    renderer sized(*w.b, w.db);
    EXPECT_EQ(sized.size(), (extent2d{64, 64}));
    EXPECT_TRUE(sized.render().ok());
}

TEST_F(renderer_fixture, a_resize_changes_the_frames_viewport_and_the_backends_target) {
    add_world();
    ASSERT_TRUE(r.resize(96, 40).ok());
    EXPECT_EQ(w.b->default_target_size(), (extent2d{96, 40}));
    ASSERT_TRUE(r.render().ok());
    bool seen = false;
    dispatch(r.last_stream(), [&](const auto& c, std::size_t, std::size_t) {
        if constexpr (std::is_same_v<std::remove_cvref_t<decltype(c)>, set_viewport_cmd>) {
            EXPECT_EQ(c.width, 96);
            EXPECT_EQ(c.height, 40);
            seen = true;
        }
    });
    EXPECT_TRUE(seen);
    EXPECT_FALSE(r.resize(0, 40).ok());
    EXPECT_EQ(r.size(), (extent2d{96, 40}));
}

TEST_F(renderer_fixture, passes_run_in_the_order_added) {
    r.add_pass(std::make_unique<clear_pass>("clear"));
    add_world("world");
    add_world("overlay");
    ASSERT_TRUE(r.render().ok());
    EXPECT_EQ(pass_labels(r.last_stream()), (std::vector<std::string>{"clear", "world", "overlay"}));
}

TEST_F(renderer_fixture, disabled_pass_emits_nothing_and_reenabling_restores_it) {
    r.submit(instance(m, test::at(0, 0, -5)));
    default_pass& world = add_world();
    world.enabled = false;
    ASSERT_TRUE(r.render().ok());
    EXPECT_TRUE(r.last_stream().empty());
    world.enabled = true;
    ASSERT_TRUE(r.render().ok());
    EXPECT_EQ(r.last_stream().counts().draws, 1u);
}

TEST_F(renderer_fixture, pass_replaced_at_run_time_takes_effect_next_frame) {
    add_world("world");
    ASSERT_TRUE(r.render().ok());
    ASSERT_TRUE(r.replace_pass(0, std::make_unique<clear_pass>("clear only")).ok());
    ASSERT_TRUE(r.render().ok());
    EXPECT_EQ(pass_labels(r.last_stream()), (std::vector<std::string>{"clear only"}));
    EXPECT_EQ(r.replace_pass(5, std::make_unique<clear_pass>()).err().code, log_code::out_of_range);
}

TEST_F(renderer_fixture, clear_pass_clears_without_drawing) {
    auto cp = std::make_unique<clear_pass>("depth clear");
    cp->clear_flags = clear_depth_bit;
    r.add_pass(std::move(cp));
    r.submit(instance(m, test::at(0, 0, -5)));
    ASSERT_TRUE(r.render().ok());
    std::uint32_t flags = 0;
    dispatch(r.last_stream(), [&](const auto& c) {
        if constexpr (std::is_same_v<std::decay_t<decltype(c)>, begin_pass_cmd>) flags = c.clear_flags;
    });
    EXPECT_EQ(flags, clear_depth_bit);
    EXPECT_EQ(r.last_stream().counts().draws, 0u);
}

TEST_F(renderer_fixture, clear_submission_list_leaves_nothing_to_draw) {
    add_world();
    r.submit(instance(m, test::at(0, 0, -5)));
    ASSERT_TRUE(r.render().ok());
    EXPECT_EQ(r.stats().visible_instances, 1u);
    r.clear_submission_list();
    ASSERT_TRUE(r.render().ok());
    EXPECT_EQ(r.stats().visible_instances, 0u);
    EXPECT_EQ(r.last_stream().counts().draws, 0u);
}

TEST_F(renderer_fixture, referenced_list_is_drawn_beside_the_own_list) {
    add_world();
    submission_list app_list;
    app_list.submit(w.db, instance(m, test::at(1, 0, -5)));
    app_list.submit(w.db, instance(m, test::at(-1, 0, -5)));
    app_list.precompile();
    r.submit(app_list);
    r.submit(instance(m, test::at(0, 0, -6)));
    ASSERT_TRUE(r.render().ok());
    EXPECT_EQ(r.stats().visible_instances, 3u);
    EXPECT_EQ(r.last_stream().counts().draws, 1u);  // same material and mesh: one batch across lists
}

TEST_F(renderer_fixture, two_passes_write_disjoint_instance_ranges) {
    add_world("a");
    add_world("b");
    r.submit(instance(m, test::at(0, 0, -5)));
    r.submit(instance(m, test::at(0, 0, -7)));
    ASSERT_TRUE(r.render().ok());
    std::vector<std::uint32_t> firsts;
    std::set<std::uint64_t> bases;
    dispatch(r.last_stream(), [&](const auto& c) {
        using C = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<C, draw_indexed_cmd>) firsts.push_back(c.first_instance);
        if constexpr (std::is_same_v<C, bind_instances_cmd>) bases.insert(c.offset);
    });
    EXPECT_EQ(firsts, (std::vector<std::uint32_t>{0, 2}));
    EXPECT_EQ(bases, (std::set<std::uint64_t>{0}));  // the first frame's region
    // The transforms were written in place, not carried by the stream: each pass's, front to back.
    EXPECT_EQ(r.last_stream().counts().of(command_type::update_buffer), 0u);
    const std::span<const std::byte> data = r.last_instance_data();
    ASSERT_EQ(data.size(), 4 * instance_stride);
    std::vector<float> zs;
    for (int i = 0; i < 4; ++i) {
        instance_record t;
        std::memcpy(&t, data.data() + i * sizeof t, sizeof t);
        zs.push_back(t.rows[2].w);
    }
    EXPECT_EQ(zs, (std::vector<float>{-5, -7, -5, -7}));
    EXPECT_EQ(w.b->counters().errors, 0u);
}

TEST_F(renderer_fixture, each_frame_writes_its_own_region_of_the_instance_buffer) {
    add_world();
    r.submit(instance(m, test::at(0, 0, -5)));
    std::vector<std::uint64_t> bases;
    for (int f = 0; f < 8; ++f) {
        ASSERT_TRUE(r.render().ok());
        dispatch(r.last_stream(), [&](const auto& c) {
            if constexpr (std::is_same_v<std::decay_t<decltype(c)>, bind_instances_cmd>) bases.push_back(c.offset);
        });
    }
    // Six regions of 1024 instances: no region comes back before six frames have passed.
    const std::uint64_t region = 1024 * instance_stride;
    EXPECT_EQ(bases, (std::vector<std::uint64_t>{0, region, 2 * region, 3 * region, 4 * region, 5 * region, 0, region}));
}

}  // namespace
}  // namespace pace

#include "pace/passes/overlay_pass.hpp"

namespace pace {
namespace {

TEST(overlay_pass, text_becomes_quads_drawn_in_one_call_over_the_frame) {
    auto b = make_null_backend({.width = 64, .height = 64});
    scene_database db(*b);
    renderer r(*b, db, 64, 64);
    auto made = overlay_pass::create(*b, "hud", 64);
    ASSERT_TRUE(made.ok()) << made.err().message;
    overlay_pass& hud = **made;
    hud.add_text({4, 4}, "Hi", {255, 255, 255, 255});
    const std::uint32_t text_quads = hud.quads();
    EXPECT_GT(text_quads, 2u);  // strokes of two letters
    hud.add_rect({0, 0}, {10, 10}, {0, 0, 0, 128});
    EXPECT_EQ(hud.quads(), text_quads + 1);
    r.add_pass(std::move(*made));
    ASSERT_TRUE(r.render().ok());
    EXPECT_EQ(r.last_stream().counts().draws, 1u);
    EXPECT_EQ(r.last_stream().counts().triangles, 2u * (text_quads + 1));
    EXPECT_EQ(b->counters().errors, 0u);
    // Cleared: nothing to draw, no pass at all.
    hud.clear();
    ASSERT_TRUE(r.render().ok());
    EXPECT_EQ(r.last_stream().counts().draws, 0u);
    EXPECT_EQ(r.last_stream().counts().of(command_type::begin_pass), 0u);
    // More than max_quads are dropped, not written past the ring.
    for (int i = 0; i < 100; ++i) hud.add_rect({0, 0}, {1, 1}, {1, 2, 3, 4});
    EXPECT_EQ(hud.quads(), 64u);
    hud.add_text({0, 0}, "more", {255, 255, 255, 255});
    EXPECT_EQ(hud.quads(), 64u);
    ASSERT_TRUE(r.render().ok());
    EXPECT_EQ(b->counters().errors, 0u);
}

}  // namespace
}  // namespace pace
