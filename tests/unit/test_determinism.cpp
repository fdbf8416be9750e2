// The parallel pipeline's promise: the same frame gives the same command stream for any thread
// count and any sort algorithm (label parallel; runs under TSan).
#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include "pace/device/null_backend.hpp"
#include "pace/scenes/pacemark_scene.hpp"

namespace pace {
namespace {

std::uint64_t frame_hash(std::uint32_t threads, sort_algorithm sort, std::uint32_t instances, std::uint64_t frame,
                         std::uint32_t& visible, bool showcase = false) {
    auto b = make_null_backend();
    auto s = pacemark::scene::create(*b, {.instances = instances, .showcase = showcase});
    EXPECT_TRUE(s.ok());
    (*s)->renderer().set_threads(threads);
    (*s)->renderer().set_sort(sort);
    // Two frames: the first culls the new list flat, the second through its grid. (The
    // showcase's HUD prints the previous frame's times: one frame there.)
    for (std::uint64_t f = showcase ? frame : frame - 1; f <= frame; ++f) {
        (*s)->set_frame(f);
        EXPECT_TRUE((*s)->renderer().render().ok());
    }
    visible = (*s)->renderer().stats().visible_instances;
    EXPECT_EQ(b->counters().errors, 0u);
    return (*s)->renderer().frame_hash();
}

#if defined(__SANITIZE_THREAD__)
// tbb::parallel_sort runs inside Debian's libtbb, which is not built with ThreadSanitizer: TSan
// cannot see its synchronisation, so the TSan build checks Pace's own sorts only.
constexpr sort_algorithm sorts_to_check[] = {sort_algorithm::std_sort, sort_algorithm::radix};
#else
constexpr sort_algorithm sorts_to_check[] = {sort_algorithm::std_sort, sort_algorithm::tbb_sort, sort_algorithm::radix};
#endif

TEST(determinism, stream_is_identical_for_1_2_4_threads_and_every_sort) {
    const tbb::global_control allow_four(tbb::global_control::max_allowed_parallelism, 4);
    std::uint32_t visible = 0;
    const std::uint64_t reference = frame_hash(1, sort_algorithm::std_sort, 60'000, 33, visible);
    EXPECT_GT(visible, 1000u);
    for (std::uint32_t threads : {1u, 2u, 4u})
        for (sort_algorithm sort : sorts_to_check) {
            std::uint32_t v = 0;
            EXPECT_EQ(frame_hash(threads, sort, 60'000, 33, v), reference)
                << threads << " threads, sort " << int(sort);
            EXPECT_EQ(v, visible);
        }
}

TEST(determinism, passes_prepared_side_by_side_give_the_same_frame_for_any_threads) {
    // The showcase: a shadow map, glass (translucent jobs), two-pass coated boxes, sky, post, HUD.
    const tbb::global_control allow_four(tbb::global_control::max_allowed_parallelism, 4);
    std::uint32_t visible = 0;
    const std::uint64_t reference = frame_hash(1, sort_algorithm::std_sort, 20'000, 12, visible, true);
    EXPECT_GT(visible, 1000u);
    for (std::uint32_t threads : {2u, 4u}) {
        std::uint32_t v = 0;
        EXPECT_EQ(frame_hash(threads, sort_algorithm::radix, 20'000, 12, v, true), reference) << threads << " threads";
        EXPECT_EQ(v, visible);
    }
}

TEST(determinism, parallel_culling_counts_what_a_serial_sphere_test_counts) {
    auto b = make_null_backend();
    auto s = pacemark::scene::create(*b, {.instances = 60'000});
    ASSERT_TRUE(s.ok());
    (*s)->renderer().set_threads(2);
    for (std::uint64_t f : {70, 71}) {  // the second frame culls through the list's grid
        (*s)->set_frame(f);
        ASSERT_TRUE((*s)->renderer().render().ok());
    }
    const frustum f = (*s)->world().camera.get_frustum();
    const std::uint32_t side = pacemark::grid_side(60'000);
    std::uint32_t visible = 0;
    for (std::uint32_t i = 0; i < 60'000; ++i) visible += f.intersects({pacemark::cell_center(i, side), std::sqrt(3.0f) / 2.0f});
    EXPECT_EQ((*s)->renderer().stats().visible_instances, visible);
}

}  // namespace
}  // namespace pace
