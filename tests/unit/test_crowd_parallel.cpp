// Crowds updated in parallel and drawn for any thread count (label parallel; runs under TSan):
// the agents' state written from worker threads without locks, and the same frame (its LOD
// levels, stream and instance data) for 1, 2 and 4 threads.
#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <cstring>

#include "pace/device/null_backend.hpp"
#include "pace/base/parallel.hpp"
#include "pace/scenes/pacemark_scene.hpp"

namespace pace {
namespace {

struct crowd_frame {
    std::uint64_t hash = 0;
    std::vector<std::uint8_t> levels;
    std::array<std::uint32_t, max_lod_levels> per_level{};
};

crowd_frame render_crowd(std::uint32_t threads, std::uint32_t agents, std::uint64_t frames) {
    auto b = make_null_backend({.width = 640, .height = 360});
    auto s = pacemark::scene::create(*b, {.instances = agents, .width = 640, .height = 360, .crowd_scene = true});
    EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.err().message);
    if (!s.ok()) return {};
    (*s)->renderer().set_threads(threads);
    for (std::uint64_t f = 0; f <= frames; ++f) {
        (*s)->set_frame(f);  // the update runs on the renderer's workers
        EXPECT_TRUE((*s)->renderer().render().ok());
    }
    EXPECT_EQ(b->counters().errors, 0u);
    crowd_frame out;
    out.hash = (*s)->renderer().frame_hash();
    const std::span<const std::uint8_t> levels = (*s)->get_crowd()->agents().levels_of_pass(0);
    out.levels.assign(levels.begin(), levels.end());
    out.per_level = (*s)->renderer().stats().lod_instances;
    return out;
}

TEST(crowd_parallel, levels_and_frame_are_identical_for_1_2_4_threads) {
    const tbb::global_control allow_four(tbb::global_control::max_allowed_parallelism, 4);
    const crowd_frame reference = render_crowd(1, 40'000, 12);
    std::uint32_t drawn_levels = 0;
    for (std::uint32_t n : reference.per_level) drawn_levels += n > 0;
    EXPECT_GE(drawn_levels, 2u) << "the frame draws more than one LOD level";
    for (std::uint32_t threads : {2u, 4u}) {
        const crowd_frame f = render_crowd(threads, 40'000, 12);
        EXPECT_EQ(f.hash, reference.hash) << threads << " threads";
        EXPECT_EQ(f.levels, reference.levels) << threads << " threads";
        EXPECT_EQ(f.per_level, reference.per_level) << threads << " threads";
    }
}

TEST(crowd_parallel, state_written_from_worker_threads_is_what_the_queue_draws) {
    const tbb::global_control allow_four(tbb::global_control::max_allowed_parallelism, 4);
    auto b = make_null_backend({.width = 320, .height = 180});
    auto s = pacemark::scene::create(*b, {.instances = 30'000, .width = 320, .height = 180, .crowd_scene = true});
    ASSERT_TRUE(s.ok());
    (*s)->get_crowd()->frozen = true;  // only this test moves the agents
    instance_set& agents = (*s)->get_crowd()->agents();
    renderer& r = (*s)->renderer();
    r.set_threads(4);
    // Every agent moved and retinted from the workers, each element by one thread, no locks.
    r.run_on_workers([&] {
        parallel_for(std::size_t(0), std::size_t(agents.size()), [&](std::size_t i) {
            agents.positions()[i].y += 0.5f;
            agents.tints()[i] = 0xff000000u | std::uint32_t(i & 0xffffff);
        });
    });
    ASSERT_TRUE(r.render().ok());
    // The records the frame wrote hold the new state: each at y + 0.5 (translation row 1) with its
    // tint, which names the agent.
    const std::span<const std::byte> data = r.last_instance_data();
    const std::size_t records = data.size() / instance_stride;
    ASSERT_GT(records, 1000u);
    std::size_t agents_seen = 0;
    for (std::size_t k = 0; k < records; ++k) {
        instance_record rec;
        std::memcpy(&rec, data.data() + k * instance_stride, instance_stride);
        if (rec.tint == white_tint) continue;  // the ground
        const std::size_t i = rec.tint & 0xffffff;
        ASSERT_LT(i, agents.size());
        EXPECT_FLOAT_EQ(rec.rows[1].w, agents.positions()[i].y);
        EXPECT_FLOAT_EQ(rec.rows[1].w, 0.5f);
        EXPECT_FLOAT_EQ(rec.rows[0].w, agents.positions()[i].x);
        ++agents_seen;
    }
    EXPECT_EQ(agents_seen, r.stats().visible_instances - 1);  // every visible agent, and the ground
}

}  // namespace
}  // namespace pace
