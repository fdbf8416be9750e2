// Walking a byte mask by its set bytes: every nonzero byte once, in order, for masks of every
// kind (empty, full, sparse, any nonzero value) and ranges that start and end mid-word.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "pace/base/byte_mask.hpp"

namespace pace {
namespace {

TEST(byte_mask, every_nonzero_byte_is_visited_once_in_order) {
    std::mt19937 rng(21);
    for (const int density : {0, 1, 30, 90, 100})  // percent of bytes set
        for (const std::size_t n : {0u, 1u, 63u, 64u, 65u, 130u, 1000u}) {
            std::vector<std::uint8_t> mask(n + 64, 0xee);  // bytes past the end that must not be read as set
            for (std::size_t i = 0; i < n; ++i) mask[i] = int(rng() % 100) < density ? std::uint8_t(1 + rng() % 255) : 0;
            for (const std::size_t begin : {std::size_t(0), std::min<std::size_t>(n, 3)}) {
                std::vector<std::size_t> seen, want;
                for_each_nonzero(mask.data(), begin, n, [&](std::size_t i) { seen.push_back(i); });
                for (std::size_t i = begin; i < n; ++i)
                    if (mask[i]) want.push_back(i);
                EXPECT_EQ(seen, want) << density << "% of " << n << " from " << begin;
            }
        }
}

TEST(byte_mask, bits_are_the_nonzero_bytes) {
    std::uint8_t mask[64] = {};
    EXPECT_EQ(nonzero_bits(mask), 0u);
    mask[0] = 1, mask[17] = 0x80, mask[63] = 0xff;
    EXPECT_EQ(nonzero_bits(mask), (std::uint64_t(1) << 0) | (std::uint64_t(1) << 17) | (std::uint64_t(1) << 63));
    for (auto& b : mask) b = 2;
    EXPECT_EQ(nonzero_bits(mask), ~std::uint64_t(0));
}

}  // namespace
}  // namespace pace
