// The copy stage's records of an instance set: the four-at-a-time path against the
// one-at-a-time reference and against make_instance_record (the same bytes), over index lists
// that leave tails and repeat.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "set_records.hpp"

namespace pace {
namespace {

TEST(set_records, four_at_a_time_write_the_bytes_make_instance_record_builds) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> pos(-500.0f, 500.0f), unit(-1.0f, 1.0f), size(0.5f, 1.5f), blend(-0.2f, 1.2f);
    const std::size_t n = 1000;
    std::vector<glm::vec3> p(n);
    std::vector<glm::quat> q(n);
    std::vector<float> s(n);
    std::vector<std::uint32_t> tints(n);
    std::vector<instance_animation> a(n);
    for (std::size_t i = 0; i < n; ++i) {
        p[i] = {pos(rng), pos(rng), pos(rng)};
        q[i] = glm::normalize(glm::quat(unit(rng), unit(rng), unit(rng), unit(rng)));
        s[i] = size(rng);
        tints[i] = std::uint32_t(rng());
        a[i] = {.clip = std::uint16_t(rng() % 5000), .blend_clip = std::uint16_t(rng() % 5000), .blend = blend(rng),
                .start = pos(rng), .speed = unit(rng)};
        if (i % 7 == 0) a[i].blend = float(rng() % 256) / 255.0f + 0.5f / 255.0f;  // a rounding tie
    }
    const set_record_arrays arrays{.positions = p.data(), .rotations = q.data(), .scales = s.data(), .tints = tints.data(),
                                   .animations = a.data()};
    for (const std::size_t count : {0u, 1u, 3u, 4u, 5u, 64u, 999u}) {
        std::vector<std::uint32_t> index(count);
        for (auto& i : index) i = std::uint32_t(rng() % n);
        std::vector<std::byte> out(count * instance_stride, std::byte{0x5a}), ref(count * instance_stride, std::byte{0xa5});
        write_set_records(arrays, index.data(), count, out.data());
        write_set_records_scalar(arrays, index.data(), count, ref.data());
        for (std::size_t k = 0; k < count; ++k) {
            const std::uint32_t i = index[k];
            const instance_record want = make_instance_record(p[i], q[i], s[i], tints[i], a[i]);
            ASSERT_EQ(std::memcmp(out.data() + k * instance_stride, &want, instance_stride), 0) << count << " " << k;
            ASSERT_EQ(std::memcmp(ref.data() + k * instance_stride, &want, instance_stride), 0) << count << " " << k;
        }
    }
}

}  // namespace
}  // namespace pace
