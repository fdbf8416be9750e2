// The cull stage's level choice: the eight-at-a-time path against lod_thresholds::select, one
// instance at a time (every level and (level, variant) number the same), and the counts per
// (level, variant) against a plain tally.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "level_pick.hpp"

namespace pace {
namespace {

TEST(level_pick, eight_at_a_time_picks_the_levels_select_picks) {
    std::mt19937 rng(11);
    // The crowd's thresholds (three levels, the last the impostor) and a five-level chain.
    const std::vector<std::vector<float>> chains = {{120.0f, 40.0f, 0.0f}, {300.0f, 150.0f, 60.0f, 12.0f, 0.0f}, {0.0f}};
    for (const auto& chain : chains) {
        const lod_thresholds th = *lod_thresholds::make(chain, 0.1f);
        for (const bool lod : {true, false})
            for (const std::uint32_t variants : {1u, 2u, 7u})
                for (const std::size_t n : {0u, 1u, 7u, 8u, 9u, 512u, 1031u}) {
                    // Sizes around every threshold and its band, previous levels of every kind
                    // (none, each level, one past the levels), variants past the model's too.
                    std::vector<float> pixels(n);
                    std::vector<std::uint8_t> mask(n), variant(n), levels(n);
                    std::uniform_int_distribution<int> pick(0, int(chain.size()) - 1), prev(0, int(chain.size()) + 1);
                    std::uniform_real_distribution<float> band(0.8f, 1.2f), any(0.0f, 400.0f);
                    for (std::size_t i = 0; i < n; ++i) {
                        pixels[i] = i % 3 == 0 ? any(rng) : chain[std::size_t(pick(rng))] * band(rng);
                        if (i % 17 == 0) pixels[i] = chain[std::size_t(pick(rng))] * (i % 2 ? 1.1f : 0.9f);  // on a band's edge
                        mask[i] = std::uint8_t(rng() % 5 != 0);
                        variant[i] = std::uint8_t(rng() % 9);
                        const int p = prev(rng);
                        levels[i] = p > int(chain.size()) ? no_level : std::uint8_t(p);
                    }
                    std::vector<std::uint8_t> levels_ref = levels;
                    std::vector<std::uint16_t> combination(n, 7), combination_ref(n, 7);
                    pick_levels(th, lod, variants, pixels.data(), mask.data(), variant.data(), n, levels.data(), combination.data());
                    pick_levels_scalar(th, lod, variants, pixels.data(), mask.data(), variant.data(), n, levels_ref.data(),
                                       combination_ref.data());
                    std::size_t changed = 0;
                    for (std::size_t i = 0; i < n; ++i) {
                        ASSERT_EQ(levels[i], levels_ref[i]) << chain.size() << " " << n << " " << i;
                        ASSERT_EQ(combination[i], combination_ref[i]) << chain.size() << " " << n << " " << i;
                        if (mask[i]) {
                            ASSERT_LT(levels[i], lod ? chain.size() : 1u);
                            EXPECT_EQ(combination[i], levels[i] * variants + std::min<std::uint32_t>(variant[i], variants - 1));
                        } else {
                            EXPECT_EQ(combination[i], no_combination);
                        }
                        changed += mask[i] && levels[i] != 0;
                    }
                    if (lod && n > 500 && chain.size() > 1) {
                        EXPECT_GT(changed, n / 4);  // the sizes reach coarser levels
                    }
                }
    }
}

TEST(level_pick, combinations_are_counted_as_a_tally_counts_them) {
    std::mt19937 rng(5);
    for (const std::uint32_t combinations : {1u, 6u, 16u, 17u, 200u})
        for (const std::size_t n : {0u, 5u, 8u, 513u, 40000u}) {
            std::vector<std::uint16_t> c(n);
            for (auto& x : c) x = rng() % 4 == 0 ? no_combination : std::uint16_t(rng() % combinations);
            std::vector<std::uint32_t> counts(combinations, 3), tally(combinations, 3);  // added to, not set
            count_combinations(c.data(), n, combinations, counts.data());
            for (std::uint16_t x : c)
                if (x != no_combination) ++tally[x];
            EXPECT_EQ(counts, tally) << combinations << " " << n;
        }
}

}  // namespace
}  // namespace pace
