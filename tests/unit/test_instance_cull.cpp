// The instance set's cull arithmetic: the eight- and four-at-a-time paths against the one-at-a-time
// reference (every mask, depth and projected size the same bits, over sizes that leave tails).
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "instance_cull.hpp"
#include "pace/frame/camera.hpp"
#include "pace/frame/sort_key.hpp"
#include "test_helpers.hpp"

namespace pace {
namespace {

std::uint32_t bits(float f) {
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    return u;
}

TEST(instance_cull, eight_and_four_at_a_time_give_the_bits_one_at_a_time_does) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> pos(-60.0f, 60.0f), unit(-1.0f, 1.0f), size(0.5f, 1.5f);
    const camera cam = test::forward_camera(100.0f);
    for (const bool perspective : {true, false}) {
        instance_cull_view view{.planes = cam.get_frustum().planes, .eye = cam.position(), .inv_far = 1.0f / 100.0f,
                                .centre = {0.1f, 0.9f, -0.05f}, .radius = 1.2f, .lod_scale = 720.0f, .perspective = perspective};
        for (const std::size_t n : {0u, 1u, 3u, 4u, 7u, 8u, 12u, 15u, 513u, 4099u}) {
            std::vector<glm::vec3> p(n);
            std::vector<glm::quat> q(n);
            std::vector<float> s(n);
            for (std::size_t i = 0; i < n; ++i) {
                p[i] = {pos(rng), pos(rng) * 0.1f, pos(rng) - 40.0f};
                q[i] = glm::normalize(glm::quat(unit(rng), unit(rng), unit(rng), unit(rng)));
                s[i] = size(rng);
            }
            std::vector<std::uint8_t> mask(n, 9), mask_ref(n, 9);
            std::vector<float> depth(n), depth_ref(n);
            std::vector<float> pixels(n), pixels_ref(n);
            cull_instances(view, p.data(), q.data(), s.data(), n, mask.data(), depth.data(), pixels.data());
            cull_instances_scalar(view, p.data(), q.data(), s.data(), n, mask_ref.data(), depth_ref.data(), pixels_ref.data());
            // The four-at-a-time path alone (the processor may take eight at a time above).
            std::vector<std::uint8_t> mask4(n, 9);
            std::vector<float> depth4(n), pixels4(n);
            cull_instances_sse2(view, p.data(), q.data(), s.data(), n, mask4.data(), depth4.data(), pixels4.data());
            std::size_t visible = 0;
            for (std::size_t i = 0; i < n; ++i) {
                ASSERT_EQ(mask[i], mask_ref[i]) << n << " " << i;
                ASSERT_EQ(bits(depth[i]), bits(depth_ref[i])) << n << " " << i;
                ASSERT_EQ(bits(pixels[i]), bits(pixels_ref[i])) << n << " " << i;
                ASSERT_EQ(mask4[i], mask_ref[i]) << n << " " << i;
                ASSERT_EQ(bits(depth4[i]), bits(depth_ref[i])) << n << " " << i;
                ASSERT_EQ(bits(pixels4[i]), bits(pixels_ref[i])) << n << " " << i;
                visible += mask[i];
            }
            if (n > 500) {  // the camera sees some and not others
                EXPECT_GT(visible, n / 20) << n;
                EXPECT_LT(visible, n) << n;
            }
            // The reference is the set's sphere: the glm rotation of the centre, moved.
            for (std::size_t i = 0; i < std::min<std::size_t>(n, 16); ++i) {
                const glm::vec3 w = p[i] + q[i] * (view.centre * s[i]);
                const float d = glm::length(w - view.eye);
                EXPECT_EQ(bits(depth_ref[i]), bits(d * view.inv_far)) << i;
            }
        }
    }
}

}  // namespace
}  // namespace pace
