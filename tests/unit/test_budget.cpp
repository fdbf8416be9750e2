// The memory budget and the checked arithmetic every reader uses on declared numbers.
#include <gtest/gtest.h>

#include <limits>

#include "pace/base/budget.hpp"

namespace pace {
namespace {

constexpr std::uint64_t top = std::numeric_limits<std::uint64_t>::max();

TEST(budget, products_and_sums_past_64_bits_saturate_instead_of_wrapping) {
    EXPECT_EQ(saturating_mul(1ull << 32, 1ull << 31), 1ull << 63);
    EXPECT_EQ(saturating_mul(1ull << 32, 1ull << 32), top);
    EXPECT_EQ(saturating_mul(top, 0), 0u);
    EXPECT_EQ(saturating_add(top - 1, 1), top);
    EXPECT_EQ(saturating_add(top - 1, 2), top);
    // The accessor end a 2^64 - 2^30 offset would have wrapped to a small number.
    EXPECT_EQ(saturating_add(18446744072635809792ull, 1ull << 31), top);
}

TEST(budget, sizes_read_and_print_in_binary_units) {
    EXPECT_EQ(*parse_bytes("4096"), 4096u);
    EXPECT_EQ(*parse_bytes("512M"), 512ull << 20);
    EXPECT_EQ(*parse_bytes("1.5G"), 3ull << 29);
    EXPECT_EQ(*parse_bytes("2GiB"), 2ull << 30);
    EXPECT_EQ(*parse_bytes("64k"), 64ull << 10);
    for (const char* bad : {"", "0", "-1G", "1X", "G", "nan", "1e30T", "12 M"}) EXPECT_FALSE(parse_bytes(bad).ok()) << bad;
    EXPECT_EQ(format_bytes(512), "512 B");
    EXPECT_EQ(format_bytes(768ull << 20), "768 MiB");
    EXPECT_EQ(format_bytes(3ull << 29), "1.5 GiB");
    EXPECT_EQ(format_bytes(top), "more than 16 EiB");
}

TEST(budget, the_default_is_a_thirty_second_of_memory_and_at_least_256_mib) {
    const std::uint64_t physical = physical_memory_bytes();
    ASSERT_GT(physical, 0u);
    EXPECT_EQ(default_memory_budget(), std::max<std::uint64_t>(physical / 32, 256ull << 20));
    set_memory_budget(300ull << 20);
    EXPECT_EQ(memory_budget(), 300ull << 20);
    EXPECT_EQ(memory_account("x").budget(), 300ull << 20);
    set_memory_budget(0);
    EXPECT_EQ(memory_budget(), default_memory_budget());
}

TEST(budget, an_account_refuses_the_first_charge_past_it_naming_owner_cost_and_budget) {
    memory_account a("crowd.gltf", 100ull << 20);
    EXPECT_TRUE(a.charge(60ull << 20, "image 0").ok());
    EXPECT_TRUE(a.fits(40ull << 20));
    EXPECT_FALSE(a.fits((40ull << 20) + 1));
    const status s = a.charge(50ull << 20, "image 1 (4096x4096 RGBA8, decoded)");
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.err().code, log_code::over_budget);
    EXPECT_EQ(s.err().message, "crowd.gltf: image 1 (4096x4096 RGBA8, decoded) would take 50 MiB, and with the 60 MiB already "
                               "held that is past the memory budget of 100 MiB (--memory-budget sets it)");
    EXPECT_EQ(a.held(), 60ull << 20);  // a refused charge adds nothing
    EXPECT_FALSE(a.charge(top, "a saturated product").ok());
    a.release(60ull << 20);
    EXPECT_EQ(a.held(), 0u);
    EXPECT_TRUE(a.charge(100ull << 20, "all of it").ok());
}

}  // namespace
}  // namespace pace
