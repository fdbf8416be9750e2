#include <gtest/gtest.h>

#include "pace/frame/sort_key.hpp"

namespace pace {
namespace {

namespace sk = sort_key;

TEST(sort_key, field_positions_are_pinned) {
    EXPECT_EQ(sk::encode(0xab, false, 0, 0), 0xab00000000000000ull);
    EXPECT_EQ(sk::encode(0, false, 0xffff, 0), 0x007fff8000000000ull);
    EXPECT_EQ(sk::encode(0, false, 0, 0xffffff), 0x0000000000ffffffull);
    EXPECT_EQ(sk::encode(0, false, 0, 0, 0x7fff), 0x0000007fff000000ull);
    EXPECT_EQ(sk::encode(0, false, 0, 0, 0x18001), 0x0000000001000000ull);  // the low 15 bits only
    EXPECT_EQ(sk::encode(0, true, 0, sk::max_depth), 0x0080000000000000ull);  // far->near: depth inverted
    EXPECT_EQ(sk::encode(0, true, 0, 0), 0x00ffffff80000000ull);
    EXPECT_EQ(sk::encode(0, true, 0xffff, sk::max_depth), 0x008000007fff8000ull);
    EXPECT_EQ(sk::encode(0, true, 0, 0, 0x7fff) & 0x7fffu, 0u);  // reserved bits stay clear
}

TEST(sort_key, decode_inverts_encode) {
    for (bool t : {false, true}) {
        const auto d = sk::decode(sk::encode(7, t, 1234, 0x123456, 321));
        EXPECT_EQ(d.pass, 7);
        EXPECT_EQ(d.translucent, t);
        EXPECT_EQ(d.material, 1234);
        EXPECT_EQ(d.depth24, 0x123456u);
        EXPECT_EQ(d.geometry, t ? 0u : 321u);
    }
}

TEST(sort_key, earlier_pass_sorts_first_whatever_the_rest) {
    EXPECT_LT(sk::encode(0, true, 0xffff, 0), sk::encode(1, false, 0, 0));
}

TEST(sort_key, opaque_sorts_by_material_then_geometry_then_near_to_far) {
    EXPECT_LT(sk::encode(0, false, 1, sk::max_depth, 9), sk::encode(0, false, 2, 0, 0));
    EXPECT_LT(sk::encode(0, false, 1, sk::max_depth, 3), sk::encode(0, false, 1, 0, 4));
    EXPECT_LT(sk::encode(0, false, 1, 10), sk::encode(0, false, 1, 11));
}

TEST(sort_key, translucent_after_all_opaque_and_far_to_near) {
    EXPECT_LT(sk::encode(0, false, 0xffff, sk::max_depth), sk::encode(0, true, 0, sk::max_depth));
    EXPECT_LT(sk::encode(0, true, 5, 200), sk::encode(0, true, 5, 100));  // farther first
    EXPECT_LT(sk::encode(0, true, 9, 200), sk::encode(0, true, 1, 100));  // depth before material
}

TEST(sort_key, quantize_depth_clamps_and_rounds) {
    EXPECT_EQ(sk::quantize_depth(-1.0f), 0u);
    EXPECT_EQ(sk::quantize_depth(0.0f), 0u);
    EXPECT_EQ(sk::quantize_depth(1.0f), sk::max_depth);
    EXPECT_EQ(sk::quantize_depth(2.0f), sk::max_depth);
    EXPECT_LT(sk::quantize_depth(0.25f), sk::quantize_depth(0.5f));
    // The far end must not wrap to the near end of the 24-bit field.
    EXPECT_LT(sk::encode(0, false, 0, sk::quantize_depth(0.5f)), sk::encode(0, false, 0, sk::quantize_depth(1.0f)));
}

}  // namespace
}  // namespace pace
