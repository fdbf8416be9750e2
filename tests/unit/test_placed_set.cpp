// Instance sets placed in memory a device reads (instance_set::place): one region per frame in
// flight, each frame writing its own, so what frame N reads stays as it was while frame N + 1 is
// written; in-place writers, adds, removes and growth keep the state; the memory is told of every
// block and every move.
#include <gtest/gtest.h>

#include <cstring>
#include <map>

#include "device_instance_memory.hpp"
#include "pace/frame/instance_set.hpp"
#include "pace/device/null_backend.hpp"
#include "pace/frame/renderer.hpp"
#include "test_helpers.hpp"

namespace pace {
namespace {

// Heap blocks standing in for a device's, with what was asked of them.
struct fake_memory final : instance_memory {
    std::uint32_t count = 3;
    std::map<std::byte*, std::unique_ptr<std::byte[]>> blocks;
    std::uint32_t allocated = 0, released = 0;
    std::vector<std::pair<const instance_set*, instance_set*>> moves;
    std::uint32_t regions() const override { return count; }
    result<std::byte*> allocate(std::size_t bytes) override {
        auto b = std::make_unique<std::byte[]>(bytes);
        std::byte* p = b.get();
        blocks[p] = std::move(b);
        ++allocated;
        return p;
    }
    void release(std::byte* block) override {
        EXPECT_EQ(blocks.erase(block), 1u);
        ++released;
    }
    void moved(const instance_set* from, instance_set* to) override { moves.push_back({from, to}); }
};

struct placed_fixture : ::testing::Test {
    test::world w;
    mesh_handle mesh = w.make_mesh({w.make_material("a")});
    fake_memory memory;
    instance_set make(std::uint32_t n) {
        auto s = instance_set::create(w.db, {.levels = {{mesh}}});
        EXPECT_TRUE(s.ok());
        for (std::uint32_t i = 0; i < n; ++i) s->add({.position = {float(i), 0, 0}, .scale = 1.0f + float(i)});
        return std::move(*s);
    }
    // The positions of the set's current region as a device would read them this frame.
    static std::vector<glm::vec3> device_positions(const instance_set& set) {
        const instance_set::storage at = set.settled();
        std::vector<glm::vec3> out(set.size());
        std::memcpy(out.data(), at.block + at.region_offset + instance_set::offset_of(instance_set::position, at.capacity),
                    out.size() * sizeof(glm::vec3));
        return out;
    }
};

TEST_F(placed_fixture, each_frame_writes_its_own_region_and_leaves_the_one_before_as_it_was) {
    instance_set set = make(100);
    ASSERT_TRUE(set.place(&memory, 0).ok());
    EXPECT_TRUE(set.placed());
    std::vector<glm::vec3> read_before;
    for (std::uint32_t frame = 0; frame < 8; ++frame) {
        set.select_region(frame % memory.regions());
        const rewrite<glm::vec3> p = set.rewrite_positions();
        EXPECT_EQ(p.last.data() != p.next.data(), frame > 0) << "another region than the last frame's (frame 0: the one placed)";
        for (std::size_t i = 0; i < p.next.size(); ++i) p.next[i] = p.last[i] + glm::vec3(0, 1, 0);
        const std::vector<glm::vec3> read = device_positions(set);
        if (frame > 0) {
            // What the previous frame's device read is untouched by this frame's writes.
            const instance_set::storage at = set.settled();
            const std::size_t prev = ((frame - 1) % memory.regions()) * instance_set::region_bytes(at.capacity);
            std::vector<glm::vec3> still(set.size());
            std::memcpy(still.data(), at.block + prev, still.size() * sizeof(glm::vec3));
            EXPECT_EQ(still, read_before) << "frame " << frame;
        }
        for (std::uint32_t i = 0; i < 100; ++i) {
            ASSERT_EQ(read[i], glm::vec3(float(i), float(frame + 1), 0)) << "frame " << frame << ", instance " << i;
            ASSERT_EQ(std::as_const(set).positions()[i], read[i]);
            ASSERT_EQ(std::as_const(set).scales()[i], 1.0f + float(i)) << "an array never written stays in every region";
        }
        read_before = read;
    }
    EXPECT_EQ(memory.allocated, 1u);
}

TEST_F(placed_fixture, writers_in_place_adds_removes_and_growth_keep_the_state) {
    instance_set set = make(10);
    ASSERT_TRUE(set.place(&memory, 1).ok());
    std::vector<instance_id> ids;
    for (std::uint32_t i = 0; i < 10; ++i) ids.push_back(set.id_at(i));
    for (std::uint32_t frame = 1; frame < 7; ++frame) {
        set.select_region(frame % memory.regions());
        for (glm::vec3& p : set.positions()) p.z += 1.0f;  // in place: the region is brought up to date first
        if (frame == 3) {
            ASSERT_TRUE(set.remove(ids[2]).ok());
        }
        if (frame == 4)
            for (std::uint32_t i = 0; i < 200; ++i) ids.push_back(set.add({.position = {100.0f + float(i), 0, 4.0f}}));
    }
    // Six frames of steps for the first ten (one removed), two for those added in frame 4.
    EXPECT_EQ(set.size(), 209u);
    const std::vector<glm::vec3> read = device_positions(set);
    for (std::size_t k = 0; k < ids.size(); ++k) {
        if (k == 2) continue;
        auto at = set.index_of(ids[k]);
        ASSERT_TRUE(at.ok());
        const glm::vec3 want = k < 10 ? glm::vec3(float(k), 0, 6) : glm::vec3(100.0f + float(k - 10), 0, 6);
        EXPECT_EQ(read[*at], want) << "instance " << k;
        EXPECT_EQ(std::as_const(set).positions()[*at], want) << "instance " << k;
    }
    EXPECT_GE(memory.allocated, 2u) << "it grew";
    EXPECT_EQ(memory.released, memory.allocated - 1) << "every block but the last given back";
}

TEST_F(placed_fixture, the_memory_hears_of_moves_and_of_the_set_leaving_and_the_state_survives_going_home) {
    auto made = std::make_unique<instance_set>(make(5));
    made->lod = false;
    made->show_levels = true;
    ASSERT_TRUE(made->place(&memory, 2).ok());
    instance_set* first = made.get();
    instance_set moved_to(std::move(*made));
    ASSERT_EQ(memory.moves.size(), 1u);
    EXPECT_EQ(memory.moves[0].first, first);
    EXPECT_EQ(memory.moves[0].second, &moved_to);
    EXPECT_FALSE(made->placed());
    EXPECT_EQ(made->size(), 0u);
    EXPECT_FALSE(moved_to.lod) << "the drawing options move along";
    EXPECT_TRUE(moved_to.show_levels);
    // Back into its own memory: the state comes along, the block goes back.
    ASSERT_TRUE(moved_to.place(nullptr, 0).ok());
    EXPECT_FALSE(moved_to.placed());
    EXPECT_EQ(memory.released, 1u);
    ASSERT_EQ(memory.moves.size(), 2u);
    EXPECT_EQ(memory.moves[1].second, nullptr);
    for (std::uint32_t i = 0; i < 5; ++i) EXPECT_EQ(std::as_const(moved_to).scales()[i], 1.0f + float(i));
    EXPECT_FALSE(moved_to.place(&memory, 3).ok()) << "region 3 of 3";
}

// Through a renderer: placed in the backend's memory, the set draws what it holds each frame,
// and outlives the renderer with its state.
TEST_F(placed_fixture, a_set_placed_by_a_renderer_goes_home_when_the_renderer_goes) {
    instance_set set = make(50);
    {
        renderer r(*w.b, w.db);
        r.submit(set);
        ASSERT_TRUE(r.place_on_device(set).ok());
        EXPECT_TRUE(set.placed());
        for (int frame = 0; frame < 9; ++frame) {
            const rewrite<glm::vec3> p = set.rewrite_positions();
            for (std::size_t i = 0; i < p.next.size(); ++i) p.next[i] = p.last[i] + glm::vec3(0, 0, -1);
            ASSERT_TRUE(r.render().ok());
        }
    }
    EXPECT_FALSE(set.placed());
    for (std::uint32_t i = 0; i < 50; ++i) EXPECT_EQ(std::as_const(set).positions()[i], glm::vec3(float(i), 0, -9));
}

}  // namespace
}  // namespace pace
