// The Pacemark scene drawn by each backend: the image holds only the six face colours and the
// clear colour (it is a flat-colour scene), in the places the camera puts them.
#include <map>

#include "backend_fixture.hpp"
#include "pace/scenes/pacemark_scene.hpp"

namespace pace::test {
namespace {

class pacemark_image : public ::testing::TestWithParam<backend_case> {};

TEST_P(pacemark_image, frame_zero_shows_only_face_colours_and_the_clear_colour) {
    register_backends();
    std::vector<std::string> errors;
    set_logger([&](log_level level, log_code, std::string_view m) {
        if (level == log_level::error) errors.emplace_back(m);
    });
    const std::uint32_t w = 320, h = 180;
    auto made = make_backend(GetParam().backend, {.width = w, .height = h, .context = GetParam().context, .validation = true, .validate = true});
    ASSERT_TRUE(made.ok()) << made.err().message;
    backend& b = **made;
    {
        auto s = pacemark::scene::create(b, {.instances = 8000, .width = w, .height = h});
        ASSERT_TRUE(s.ok()) << s.err().message;
        ASSERT_TRUE((*s)->renderer().render().ok());
        EXPECT_EQ((*s)->renderer().stats().visible_instances, 932u);
        auto img = b.read_pixels({});
        ASSERT_TRUE(img.ok()) << img.err().message;

        std::map<std::uint32_t, int> histogram;
        auto pack = [](rgba8 c) { return std::uint32_t(c.r) << 16 | std::uint32_t(c.g) << 8 | c.b; };
        for (std::uint32_t y = 0; y < h; ++y)
            for (std::uint32_t x = 0; x < w; ++x) ++histogram[pack(img->at(x, y))];
        std::map<std::uint32_t, int> allowed;
        const rgba8 clear = to_rgba8({0.1f, 0.1f, 0.1f, 1.0f});
        allowed[pack(clear)] = 0;
        for (std::uint32_t f = 0; f < 6; ++f) allowed[pack(to_rgba8(pacemark::face_color(f)))] = 0;
        for (auto [colour, count] : histogram)
            EXPECT_TRUE(allowed.count(colour)) << "unexpected colour " << std::hex << colour << " in " << std::dec << count
                                               << " pixels";
        // The camera looks along a gap between columns of boxes: the centre column is background;
        // above the horizon we see the boxes' -Y faces (blue), below their +Y faces (yellow).
        EXPECT_EQ(img->at(w / 2, h / 2), clear);
        EXPECT_EQ(img->at(w / 10, h - 4), to_rgba8(pacemark::face_color(2)));  // -Y, top of picture
        EXPECT_EQ(img->at(w / 10, 3), to_rgba8(pacemark::face_color(3)));      // +Y, bottom
        EXPECT_GT(histogram[pack(to_rgba8(pacemark::face_color(1)))], int(w * h / 10));  // +Z faces
        EXPECT_EQ(histogram[pack(to_rgba8(pacemark::face_color(0)))], 0);  // -Z faces point away
    }
    EXPECT_TRUE(b.finish().ok());
    EXPECT_EQ(b.counters().errors, 0u);
    EXPECT_EQ(b.counters().warnings, 0u);
    for (const std::string& e : errors) ADD_FAILURE() << "logged: " << e;
    set_logger({});
}

// Backend against backend and against goldens: the conformance suite (pacemark_* scenes).

INSTANTIATE_TEST_SUITE_P(backends, pacemark_image, ::testing::ValuesIn(headless_cases()),
                         [](const auto& info) { return info.param.label(); });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(pacemark_image);

}  // namespace
}  // namespace pace::test
