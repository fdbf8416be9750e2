// Several devices in one process (multi_device.hpp) rendering the Pacemark grid: for 2, 3 and 4
// devices, sort-last (each a slab of the grid, depth-composited) and sort-first (each a tile,
// culled against it), the composited frame equals the frame one device draws, to the bit, at
// frames 0 and 90; the slabs' visible instances add up to the whole frame's, and each tile sees
// fewer than the whole frame.
#include <gtest/gtest.h>

#include <cstring>
#include <set>

#include "../support/backend_cases.hpp"
#include "pace/device/backend_registry.hpp"
#include "pace/composite/multi_device.hpp"
#include "pace/scenes/pacemark_scene.hpp"

namespace pace::test {
namespace {

constexpr std::uint32_t width = 320, height = 180;

class multi_device_test : public ::testing::TestWithParam<backend_case> {
protected:
    void SetUp() override {
        register_backends();
        set_logger([this](log_level level, log_code, std::string_view message) {
            if (level == log_level::error) errors.emplace_back(message);
        });
    }
    void TearDown() override { set_logger({}); }
    result<std::unique_ptr<backend>> make(std::uint32_t) const {
        return make_backend(GetParam().backend, {.width = width, .height = height, .context = GetParam().context,
                                                 .validation = true, .validate = true});
    }
    pacemark::scene_config config() const { return {.instances = 8000, .width = width, .height = height}; }
    // The frame one device draws.
    image_rgba8 single(std::uint64_t frame, std::uint32_t* visible) {
        auto b = make(0);
        EXPECT_TRUE(b.ok()) << b.err().message;
        auto s = pacemark::scene::create(**b, config());
        EXPECT_TRUE(s.ok()) << s.err().message;
        (*s)->set_frame(frame);
        EXPECT_TRUE((*s)->renderer().render().ok());
        *visible = (*s)->renderer().stats().visible_instances;
        auto img = (*b)->read_pixels({});
        EXPECT_TRUE(img.ok());
        return *img;
    }
    std::vector<std::string> errors;
};

TEST_P(multi_device_test, sort_last_and_sort_first_frames_equal_the_single_device_frame) {
    std::uint32_t visible[2] = {};
    const image_rgba8 frames[2] = {single(0, &visible[0]), single(90, &visible[1])};
    for (frame_split split : {frame_split::sort_last, frame_split::sort_first})
        for (std::uint32_t n : {2u, 3u, 4u}) {
            const std::string what = std::string(to_string(split)) + ", " + std::to_string(n) + " devices";
            auto m = multi_device::create(
                n, split, width, height, [&](std::uint32_t k) { return make(k); },
                [&](backend& b, const device_share& share) { return pacemark::make_device_part(b, config(), share); });
            ASSERT_TRUE(m.ok()) << what << ": " << m.err().message;
            for (int f = 0; f < 2; ++f) {
                const status done = (*m)->render(f == 0 ? 0 : 90);
                ASSERT_TRUE(done.ok()) << what << ": " << done.err().message;
                EXPECT_EQ((*m)->frame().colour, frames[f].pixels) << what << ", frame " << (f == 0 ? 0 : 90);
                std::uint32_t sum = 0;
                for (std::uint32_t k = 0; k < n; ++k) {
                    const std::uint32_t seen = (*m)->part(k).renderer().stats().visible_instances;
                    sum += seen;
                    if (split == frame_split::sort_first) {
                        EXPECT_LT(seen, visible[f]) << what << ": tile " << k;
                    }
                }
                if (split == frame_split::sort_last) {
                    EXPECT_EQ(sum, visible[f]) << what << ": the slabs share the instances";
                } else {
                    EXPECT_GE(sum, visible[f]) << what << ": every instance in view is in a tile";
                }
            }
            if (split == frame_split::sort_first)
                for (std::uint32_t k = 0; k < n; ++k) {  // a tile's device drew nothing outside it (the scissor)
                    auto img = (*m)->device_backend(k).read_pixels({});
                    ASSERT_TRUE(img.ok());
                    const tile_rect r = split_into_tiles(width, height, n)[k];
                    std::set<std::uint32_t> outside;
                    for (std::uint32_t y = 0; y < height; ++y)
                        for (std::uint32_t x = 0; x < width; ++x)
                            if (x < r.x || x >= r.x + r.width) {
                                std::uint32_t p;
                                std::memcpy(&p, img->pixels.data() + (std::size_t(y) * width + x) * 4, 4);
                                outside.insert(p);
                            }
                    EXPECT_EQ(outside.size(), 1u) << what << ": device " << k << " drew outside its tile";
                }
            const multi_device::timings& t = (*m)->last_timings();
            ASSERT_EQ(t.device_ms.size(), n);
            const std::uint64_t frame_bytes = std::uint64_t(width) * height * 4;
            EXPECT_EQ(t.bytes, split == frame_split::sort_last ? n * frame_bytes * 2 : frame_bytes) << what;
        }
    for (const std::string& e : errors) ADD_FAILURE() << "logged: " << e;
}

TEST_P(multi_device_test, a_device_that_cannot_be_made_is_named) {
    auto m = multi_device::create(
        3, frame_split::sort_last, width, height,
        [&](std::uint32_t k) -> result<std::unique_ptr<backend>> {
            if (k == 2) return make_error(log_code::device_creation_failed, "no such device");
            return make(k);
        },
        [&](backend& b, const device_share& share) { return pacemark::make_device_part(b, config(), share); });
    ASSERT_FALSE(m.ok());
    EXPECT_NE(m.err().message.find("device 2: no such device"), std::string::npos) << m.err().message;
    auto showcase = multi_device::create(
        2, frame_split::sort_last, width, height, [&](std::uint32_t k) { return make(k); },
        [&](backend& b, const device_share& share) {
            pacemark::scene_config c = config();
            c.showcase = true;
            return pacemark::make_device_part(b, c, share);
        });
    ASSERT_FALSE(showcase.ok());
    EXPECT_NE(showcase.err().message.find("device 0: pacemark: a share of the frame is drawn of the Pacemark grid or the crowd"),
              std::string::npos)
        << showcase.err().message;
}

INSTANTIATE_TEST_SUITE_P(backends, multi_device_test, ::testing::ValuesIn(headless_cases()),
                         [](const auto& info) { return info.param.label(); });

}  // namespace
}  // namespace pace::test
