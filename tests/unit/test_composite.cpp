// Compositing on the CPU (composite.hpp): the nearest layer per pixel, ties to the lowest index
// whatever order the layers merge in, pixels no layer drew kept as layer 0's; tiles placed, and
// tiles that overlap, leave a gap or reach out of the frame refused by name.
#include <gtest/gtest.h>

#include <random>

#include "pace/composite/composite.hpp"

namespace pace {
namespace {

depth_frame random_layer(std::uint32_t w, std::uint32_t h, std::uint32_t seed) {
    std::mt19937 rng(seed);
    depth_frame f{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 4), std::vector<float>(std::size_t(w) * h)};
    for (auto& c : f.colour) c = std::uint8_t(rng());
    // A few depths only, so layers tie often; some pixels at the clear depth 1.
    for (float& d : f.depth) d = float(rng() % 5) * 0.25f;
    return f;
}

std::uint32_t pixel(const depth_frame& f, std::size_t i) {
    return std::uint32_t(f.colour[i * 4]) | std::uint32_t(f.colour[i * 4 + 1]) << 8 | std::uint32_t(f.colour[i * 4 + 2]) << 16 |
           std::uint32_t(f.colour[i * 4 + 3]) << 24;
}

TEST(depth_composite, keeps_the_nearest_layer_per_pixel_and_the_lowest_index_on_a_tie) {
    std::vector<depth_frame> layers;
    for (std::uint32_t k = 0; k < 4; ++k) layers.push_back(random_layer(37, 23, 100 + k));
    auto out = depth_composite(layers);
    ASSERT_TRUE(out.ok()) << out.err().message;
    std::size_t ties = 0;
    for (std::size_t i = 0; i < std::size_t(37) * 23; ++i) {
        std::size_t best = 0;
        for (std::size_t k = 1; k < layers.size(); ++k) {
            if (layers[k].depth[i] == layers[best].depth[i]) ++ties;
            if (layers[k].depth[i] < layers[best].depth[i]) best = k;
        }
        ASSERT_EQ(out->depth[i], layers[best].depth[i]) << "pixel " << i;
        ASSERT_EQ(pixel(*out, i), pixel(layers[best], i)) << "pixel " << i;
    }
    EXPECT_GT(ties, 100u) << "the layers tie often enough to test the rule";
}

// Binary swap merges halves of ranges in another order than one pass over the layers: (0+1) and
// (2+3), then the two; with the tie going to the range of lower indices, the frame is the same.
TEST(depth_composite, merging_ranges_pairwise_gives_the_frame_of_one_pass) {
    std::vector<depth_frame> layers;
    for (std::uint32_t k = 0; k < 4; ++k) layers.push_back(random_layer(64, 16, 7 + k));
    auto whole = depth_composite(layers);
    ASSERT_TRUE(whole.ok());
    auto merge = [](depth_frame& into, const depth_frame& over, bool over_first) {
        depth_merge(into.colour, into.depth, over.colour, over.depth, over_first);
    };
    depth_frame low = layers[0], high = layers[2];
    merge(low, layers[1], false);
    merge(high, layers[3], false);
    depth_frame from_high = high;  // merged the other way round: the lower range wins ties
    merge(from_high, low, true);
    merge(low, high, false);
    EXPECT_EQ(low.colour, whole->colour);
    EXPECT_EQ(low.depth, whole->depth);
    EXPECT_EQ(from_high.colour, whole->colour);
    EXPECT_EQ(from_high.depth, whole->depth);
}

TEST(depth_composite, a_layer_of_another_size_is_refused_by_index) {
    std::vector<depth_frame> layers{random_layer(8, 8, 1), random_layer(8, 8, 2), random_layer(8, 7, 3)};
    auto out = depth_composite(layers);
    ASSERT_FALSE(out.ok());
    EXPECT_NE(out.err().message.find("layer 2 is 8x7"), std::string::npos) << out.err().message;
    layers[2] = random_layer(8, 8, 3);
    layers[1].depth.pop_back();
    out = depth_composite(layers);
    ASSERT_FALSE(out.ok());
    EXPECT_NE(out.err().message.find("layer 1"), std::string::npos) << out.err().message;
    EXPECT_FALSE(depth_composite({}).ok());
}

TEST(tile_composite, places_the_tiles_of_a_split_and_refuses_overlaps_gaps_and_overhangs) {
    const depth_frame frame = random_layer(50, 9, 5);
    const std::vector<tile_rect> rects = split_into_tiles(50, 9, 3);
    ASSERT_EQ(rects.size(), 3u);
    EXPECT_EQ(rects[0].width + rects[1].width + rects[2].width, 50u);
    std::vector<image_tile> tiles;
    for (const tile_rect& r : rects) {
        image_tile t{r.x, r.y, {r.width, r.height, {}}};
        for (std::uint32_t y = 0; y < r.height; ++y)
            for (std::uint32_t x = 0; x < r.width * 4; ++x) t.image.pixels.push_back(frame.colour[(y * 50 + r.x) * 4 + x]);
        tiles.push_back(std::move(t));
    }
    auto out = tile_composite(tiles, 50, 9);
    ASSERT_TRUE(out.ok()) << out.err().message;
    EXPECT_EQ(out->pixels, frame.colour);

    std::vector<image_tile> gap(tiles.begin(), tiles.begin() + 2);
    out = tile_composite(gap, 50, 9);
    ASSERT_FALSE(out.ok());
    EXPECT_NE(out.err().message.find("no tile covers pixel " + std::to_string(rects[2].x) + ",0"), std::string::npos)
        << out.err().message;
    std::vector<image_tile> overlap = tiles;
    overlap[1].x -= 1;
    out = tile_composite(overlap, 50, 9);
    ASSERT_FALSE(out.ok());
    EXPECT_NE(out.err().message.find("tile 1 overlaps"), std::string::npos) << out.err().message;
    std::vector<image_tile> overhang = tiles;
    overhang[2].x += 1;
    out = tile_composite(overhang, 50, 9);
    ASSERT_FALSE(out.ok());
    EXPECT_NE(out.err().message.find("tile 2"), std::string::npos) << out.err().message;
    EXPECT_NE(out.err().message.find("reaches out of the 50x9 frame"), std::string::npos) << out.err().message;
}

}  // namespace
}  // namespace pace
