#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <stb_image.h>

#include "pace/base/image.hpp"

namespace pace {
namespace {

image_rgba8 gradient(std::uint32_t w, std::uint32_t h) {
    image_rgba8 img{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 4)};
    for (std::uint32_t y = 0; y < h; ++y)
        for (std::uint32_t x = 0; x < w; ++x) {
            std::uint8_t* p = img.pixels.data() + (std::size_t(y) * w + x) * 4;
            p[0] = std::uint8_t(x * 40), p[1] = std::uint8_t(y * 60), p[2] = 7, p[3] = 255;
        }
    return img;
}

TEST(image, png_round_trip_keeps_memory_order) {
    const auto path = std::filesystem::temp_directory_path() / "pace_image_roundtrip.png";
    const image_rgba8 img = gradient(5, 3);
    ASSERT_TRUE(write_png(img, path).ok());
    auto back = read_png(path);
    ASSERT_TRUE(back.ok()) << back.err().message;
    EXPECT_EQ(back->width, 5u);
    EXPECT_EQ(back->height, 3u);
    EXPECT_EQ(back->pixels, img.pixels);
    std::filesystem::remove(path);
}

TEST(image, png_is_written_upright_memory_row_zero_is_the_bottom_row) {
    const auto path = std::filesystem::temp_directory_path() / "pace_image_upright.png";
    ASSERT_TRUE(write_png(gradient(4, 3), path).ok());
    int w = 0, h = 0, n = 0;
    stbi_uc* raw = stbi_load(path.string().c_str(), &w, &h, &n, 4);
    ASSERT_NE(raw, nullptr);
    EXPECT_EQ(raw[1], 2 * 60);                     // file row 0 = memory row 2
    EXPECT_EQ(raw[(std::size_t(2) * 4) * 4 + 1], 0);  // file row 2 = memory row 0
    stbi_image_free(raw);
    std::filesystem::remove(path);
}

TEST(image, unreadable_files_are_named) {
    auto missing = read_png("/nonexistent/picture.png");
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.err().code, log_code::file_not_found);
    EXPECT_NE(missing.err().message.find("/nonexistent/picture.png"), std::string::npos);
    const auto junk = std::filesystem::temp_directory_path() / "pace_image_junk.png";
    std::ofstream(junk) << "not a png";
    auto bad = read_png(junk);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.err().code, log_code::parse_error);
    std::filesystem::remove(junk);
}

TEST(image, empty_image_is_not_written) {
    EXPECT_EQ(write_png(image_rgba8{}, std::filesystem::temp_directory_path() / "pace_empty.png").err().code,
              log_code::invalid_argument);
}

}  // namespace
}  // namespace pace
