// The comparator on synthetic pictures: equal images are equal, and each kind of fault is
// measured and rejected.
#include <gtest/gtest.h>

#include <cmath>

#include "../support/image_mutations.hpp"
#include "pace/compare/image_diff.hpp"

namespace pace::test {
namespace {

const compare::tolerance all_rules[] = {compare::tolerance::exact(), compare::tolerance::shaded(),
                                        {.channel = 2, .max_fraction = 0.001, .shift = 1}};

TEST(comparator, equal_images_are_equal_under_every_rule) {
    for (const compare::tolerance& t : all_rules) {
        auto s = compare::diff(picture(), picture(), t);
        ASSERT_TRUE(s.ok());
        EXPECT_TRUE(s->within);
        EXPECT_EQ(s->differing, 0u);
        EXPECT_TRUE(std::isinf(s->psnr));
        EXPECT_EQ(s->histogram[0], 64u * 48u);
        EXPECT_TRUE(s->bounds.empty);
    }
}

TEST(comparator, measures_one_changed_pixel) {
    auto s = compare::diff(one_pixel_changed(picture(), 10, 20), picture(), compare::tolerance::exact());
    ASSERT_TRUE(s.ok());
    EXPECT_FALSE(s->within);
    EXPECT_EQ(s->differing, 1u);
    EXPECT_EQ(s->max_difference, (std::array<int, 4>{128, 0, 0, 0}));
    EXPECT_DOUBLE_EQ(s->mean_difference, 128.0 / (64.0 * 48.0 * 4.0));
    EXPECT_NEAR(s->psnr, 10.0 * std::log10(255.0 * 255.0 / (128.0 * 128.0 / (64.0 * 48.0 * 4.0))), 1e-9);
    EXPECT_EQ(s->histogram[8], 1u);  // 65..128
    EXPECT_FALSE(s->bounds.empty);
    EXPECT_EQ(s->bounds.x0, 10u);
    EXPECT_EQ(s->bounds.y1, 20u);
    // The shaded rule allows 0.1% of the pixels: one of 3,072 (0.03%) passes there.
    auto shaded = compare::diff(one_pixel_changed(picture(), 10, 20), picture(), compare::tolerance::shaded());
    EXPECT_TRUE(shaded->within);
}

TEST(comparator, rejects_a_one_pixel_shift_under_every_rule) {
    for (const compare::tolerance& t : all_rules) {
        auto s = compare::diff(shifted_right(picture()), picture(), t);
        ASSERT_TRUE(s.ok());
        EXPECT_FALSE(s->within) << "shift " << t.shift << ", channel " << t.channel;
        EXPECT_GT(s->differing, 0u);
    }
}

TEST(comparator, excuses_an_isolated_edge_tie_only_with_the_shift) {
    // One pixel on a vertical edge takes its neighbour's colour: a fill-rule tie.
    image_rgba8 tie = picture();
    std::memcpy(&tie.pixels[(std::size_t(5) * 64 + 8) * 4], &tie.pixels[(std::size_t(5) * 64 + 7) * 4], 4);
    const compare::tolerance exact_shift{.shift = 1, .max_shifted_fraction = 0.001};
    EXPECT_FALSE(compare::diff(tie, picture(), compare::tolerance::exact())->within);
    auto s = compare::diff(tie, picture(), exact_shift);
    EXPECT_TRUE(s->within);
    EXPECT_EQ(s->excused, 1u);
    // A pixel whose value appears nowhere near it is not excused.
    EXPECT_FALSE(compare::diff(one_pixel_changed(picture(), 20, 20), picture(), exact_shift)->within);
}

TEST(comparator, rejects_swapped_colour_channels_under_every_rule) {
    for (const compare::tolerance& t : all_rules) EXPECT_FALSE(compare::diff(channels_swapped(picture()), picture(), t)->within);
}

TEST(comparator, says_plainly_that_images_of_different_sizes_cannot_be_compared) {
    auto s = compare::diff(cropped(picture()), picture(), compare::tolerance::exact());
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.err().message.find("sizes differ: 63x48 against 64x48"), std::string::npos) << s.err().message;
}

TEST(comparator, difference_image_and_mask_mark_the_changed_pixel) {
    const image_rgba8 a = one_pixel_changed(picture(), 3, 4), b = picture();
    const image_rgba8 d = compare::difference_image(a, b, 2);
    EXPECT_EQ(d.at(3, 4), (rgba8{255, 0, 0, 255}));  // 128 * 2, saturated
    EXPECT_EQ(d.at(4, 4), (rgba8{0, 0, 0, 255}));
    const image_rgba8 m = compare::error_mask(a, b, compare::tolerance::exact());
    EXPECT_EQ(m.at(3, 4), (rgba8{255, 0, 0, 255}));
    EXPECT_EQ(m.at(4, 4).r, 0);
    EXPECT_GT(m.at(4, 4).g, 0);
}

}  // namespace
}  // namespace pace::test
