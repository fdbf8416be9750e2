#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "pace/frame/radix_sort.hpp"

namespace pace {
namespace {

std::vector<sort_entry> random_entries(std::size_t n, std::uint64_t mask, std::uint32_t seed) {
    std::mt19937_64 rng(seed);
    std::vector<sort_entry> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = {rng() & mask, std::uint32_t(i)};
    return v;
}

void expect_matches_stable_sort(std::vector<sort_entry> v) {
    std::vector<sort_entry> expected = v;
    std::stable_sort(expected.begin(), expected.end(), [](const sort_entry& a, const sort_entry& b) { return a.key < b.key; });
    std::vector<sort_entry> scratch(v.size());
    radix_sort(v, scratch);
    ASSERT_EQ(v.size(), expected.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
        ASSERT_EQ(v[i].key, expected[i].key) << i;
        ASSERT_EQ(v[i].seq, expected[i].seq) << i;
    }
}

TEST(radix_sort, equals_a_stable_sort_on_random_keys_across_blocks) {
    expect_matches_stable_sort(random_entries(200'000, ~0ull, 1));  // several 64k blocks
}

TEST(radix_sort, equal_keys_keep_submission_order) {
    expect_matches_stable_sort(random_entries(100'000, 0xf00000000000000full, 2));  // many ties
}

TEST(radix_sort, skips_digits_that_never_vary) {
    std::vector<sort_entry> v = random_entries(1000, 0x0000ff0000ff0000ull, 3);
    for (sort_entry& e : v) e.key |= 0xab00000000000000ull;  // a constant top digit
    std::vector<sort_entry> scratch(v.size());
    EXPECT_EQ(radix_sort(v, scratch), 2);  // only bits 16..23 and 40..47 vary
    EXPECT_TRUE(std::is_sorted(v.begin(), v.end(), [](const sort_entry& a, const sort_entry& b) { return a.key < b.key; }));
}

TEST(radix_sort, trivial_inputs_are_left_alone) {
    std::vector<sort_entry> none, scratch;
    EXPECT_EQ(radix_sort(none, scratch), 0);
    std::vector<sort_entry> one{{42, 0}};
    scratch.resize(1);
    EXPECT_EQ(radix_sort(one, scratch), 0);
    EXPECT_EQ(one[0].key, 42u);
    std::vector<sort_entry> same(500, sort_entry{7, 0});
    for (std::uint32_t i = 0; i < same.size(); ++i) same[i].seq = i;
    scratch.resize(same.size());
    EXPECT_EQ(radix_sort(same, scratch), 0);
    EXPECT_EQ(same[499].seq, 499u);
}

TEST(radix_sort, words_sort_by_the_given_bits_alone_keeping_the_rest_in_order) {
    // Depth in bits 32..55 over an index below: ties stay in index order, and the index bits
    // (which vary) cost no pass.
    std::mt19937_64 rng(4);
    std::vector<std::uint64_t> v(150'000), scratch(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = (rng() % 5000) << 32 | i;
    std::vector<std::uint64_t> expected = v;
    std::stable_sort(expected.begin(), expected.end(), [](std::uint64_t a, std::uint64_t b) { return a >> 32 < b >> 32; });
    EXPECT_EQ(radix_sort(v, scratch, 0x00ffffff00000000ull), 2);  // 5000 < 2^16: two depth digits vary
    EXPECT_EQ(v, expected);
}

}  // namespace
}  // namespace pace
