#include <gtest/gtest.h>

#include "pace/base/first_fit.hpp"

namespace pace {
namespace {

TEST(first_fit, allocates_lowest_aligned_offsets_first) {
    first_fit f(1024);
    EXPECT_EQ(f.allocate(100, 1), 0u);
    EXPECT_EQ(f.allocate(10, 64), 128u);  // 100 rounded up to the alignment
    EXPECT_EQ(f.allocate(28, 1), 100u);   // the gap before 128 is reused
    EXPECT_EQ(f.free_bytes(), 1024u - 138u);
}

TEST(first_fit, refuses_what_does_not_fit) {
    first_fit f(256);
    EXPECT_EQ(f.allocate(200, 1), 0u);
    EXPECT_FALSE(f.allocate(100, 1).has_value());
    EXPECT_EQ(f.allocate(56, 1), 200u);
    EXPECT_FALSE(f.allocate(1, 1).has_value());
}

TEST(first_fit, freed_neighbours_merge_into_one_range) {
    first_fit f(300);
    const auto a = *f.allocate(100, 1), b = *f.allocate(100, 1), c = *f.allocate(100, 1);
    f.free(a, 100);
    f.free(c, 100);
    EXPECT_EQ(f.free_ranges(), 2u);
    EXPECT_FALSE(f.allocate(200, 1).has_value());
    f.free(b, 100);
    EXPECT_EQ(f.free_ranges(), 1u);
    EXPECT_EQ(f.allocate(300, 1), 0u);
}

}  // namespace
}  // namespace pace
