#include "set_records.hpp"

#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pace {

void write_set_record(const set_record_arrays& a, std::uint32_t i, std::uint32_t tint, std::byte* to) {
    const glm::mat3 m = glm::mat3_cast(a.rotations[i]) * a.scales[i];
    const glm::vec3& p = a.positions[i];
    const instance_animation& anim = a.animations[i];
    const float rows[12] = {m[0][0], m[1][0], m[2][0], p.x, m[0][1], m[1][1], m[2][1], p.y, m[0][2], m[1][2], m[2][2], p.z};
    for (int k = 0; k < 12; ++k) std::memcpy(to + offsetof(instance_record, rows) + 4 * k, &rows[k], 4);
    const std::uint32_t clips = pack_clips(anim);
    std::memcpy(to + offsetof(instance_record, tint), &tint, 4);
    std::memcpy(to + offsetof(instance_record, clips), &clips, 4);
    std::memcpy(to + offsetof(instance_record, start), &anim.start, 4);
    std::memcpy(to + offsetof(instance_record, speed), &anim.speed, 4);
}

void write_set_records_scalar(const set_record_arrays& a, const std::uint32_t* index, std::size_t count, std::byte* to) {
    for (std::size_t k = 0; k < count; ++k, to += instance_stride) write_set_record(a, index[k], a.tints[index[k]], to);
}

#if defined(__SSE2__)

void write_set_records(const set_record_arrays& a, const std::uint32_t* index, std::size_t count, std::byte* to) {
    static_assert(sizeof(glm::vec3) == 12 && sizeof(glm::quat) == 16, "packed vec3 and quat (x y z w)");
    static_assert(sizeof(instance_animation) == 16 && offsetof(instance_animation, blend) == 4 &&
                      offsetof(instance_animation, start) == 8 && offsetof(instance_animation, speed) == 12,
                  "clip words, blend, start, speed: one 16-byte load");
    static_assert(offsetof(instance_record, rows) == 0 && offsetof(instance_record, tint) == 48 &&
                  offsetof(instance_record, clips) == 52 && offsetof(instance_record, start) == 56 &&
                  offsetof(instance_record, speed) == 60);
    const __m128 one = _mm_set1_ps(1.0f), two = _mm_set1_ps(2.0f), zero = _mm_setzero_ps(), half = _mm_set1_ps(0.5f),
                 full = _mm_set1_ps(255.0f);
    const __m128i twelve_bits = _mm_set1_epi32(0xfff);
    std::size_t k = 0;
    for (; k + 4 <= count; k += 4, to += 4 * instance_stride) {
        const std::uint32_t i0 = index[k], i1 = index[k + 1], i2 = index[k + 2], i3 = index[k + 3];
        __m128 qx = _mm_loadu_ps(&a.rotations[i0].x), qy = _mm_loadu_ps(&a.rotations[i1].x);
        __m128 qz = _mm_loadu_ps(&a.rotations[i2].x), qw = _mm_loadu_ps(&a.rotations[i3].x);
        _MM_TRANSPOSE4_PS(qx, qy, qz, qw);
        const __m128 s = _mm_set_ps(a.scales[i3], a.scales[i2], a.scales[i1], a.scales[i0]);
        // glm::mat3_cast, then each column times the scale.
        const __m128 qxx = _mm_mul_ps(qx, qx), qyy = _mm_mul_ps(qy, qy), qzz = _mm_mul_ps(qz, qz);
        const __m128 qxz = _mm_mul_ps(qx, qz), qxy = _mm_mul_ps(qx, qy), qyz = _mm_mul_ps(qy, qz);
        const __m128 qwx = _mm_mul_ps(qw, qx), qwy = _mm_mul_ps(qw, qy), qwz = _mm_mul_ps(qw, qz);
        auto diagonal = [&](__m128 u, __m128 v) { return _mm_mul_ps(_mm_sub_ps(one, _mm_mul_ps(two, _mm_add_ps(u, v))), s); };
        auto twice = [&](__m128 u) { return _mm_mul_ps(_mm_mul_ps(two, u), s); };
        // Row r of the record is (m[0][r], m[1][r], m[2][r], position[r]).
        const __m128 r00 = diagonal(qyy, qzz), r01 = twice(_mm_sub_ps(qxy, qwz)), r02 = twice(_mm_add_ps(qxz, qwy));
        const __m128 r10 = twice(_mm_add_ps(qxy, qwz)), r11 = diagonal(qxx, qzz), r12 = twice(_mm_sub_ps(qyz, qwx));
        const __m128 r20 = twice(_mm_sub_ps(qxz, qwy)), r21 = twice(_mm_add_ps(qyz, qwx)), r22 = diagonal(qxx, qyy);
        const glm::vec3 &p0 = a.positions[i0], &p1 = a.positions[i1], &p2 = a.positions[i2], &p3 = a.positions[i3];
        // Each row transposed to the four records' and stored at once (the registers are few).
        auto store_row = [&](int row, __m128 c0, __m128 c1, __m128 c2, __m128 c3) {
            _MM_TRANSPOSE4_PS(c0, c1, c2, c3);
            float* f = reinterpret_cast<float*>(to) + 4 * row;
            _mm_storeu_ps(f, c0), _mm_storeu_ps(f + 16, c1), _mm_storeu_ps(f + 32, c2), _mm_storeu_ps(f + 48, c3);
        };
        store_row(0, r00, r01, r02, _mm_set_ps(p3.x, p2.x, p1.x, p0.x));
        store_row(1, r10, r11, r12, _mm_set_ps(p3.y, p2.y, p1.y, p0.y));
        store_row(2, r20, r21, r22, _mm_set_ps(p3.z, p2.z, p1.z, p0.z));
        // The animations (clip words, blend, start, speed), the clip word packed as pack_clips does.
        auto animation = [&](std::uint32_t i) { return _mm_loadu_ps(reinterpret_cast<const float*>(a.animations + i)); };
        __m128 w = animation(i0), blend = animation(i1), start = animation(i2), speed = animation(i3);
        _MM_TRANSPOSE4_PS(w, blend, start, speed);
        const __m128 x = _mm_mul_ps(_mm_min_ps(_mm_max_ps(blend, zero), one), full);
        const __m128i whole = _mm_cvttps_epi32(x);
        const __m128i rounded = _mm_sub_epi32(whole, _mm_castps_si128(_mm_cmpge_ps(_mm_sub_ps(x, _mm_cvtepi32_ps(whole)), half)));
        const __m128i words = _mm_castps_si128(w);
        const __m128i clips = _mm_or_si128(_mm_or_si128(_mm_and_si128(words, twelve_bits),
                                                        _mm_slli_epi32(_mm_and_si128(_mm_srli_epi32(words, 16), twelve_bits), 12)),
                                           _mm_slli_epi32(rounded, 24));
        const __m128 tint = _mm_castsi128_ps(_mm_set_epi32(std::int32_t(a.tints[i3]), std::int32_t(a.tints[i2]),
                                                           std::int32_t(a.tints[i1]), std::int32_t(a.tints[i0])));
        store_row(3, tint, _mm_castsi128_ps(clips), start, speed);  // the last 16 bytes: tint, clips, start, speed
    }
    write_set_records_scalar(a, index + k, count - k, to);
}

#else

void write_set_records(const set_record_arrays& a, const std::uint32_t* index, std::size_t count, std::byte* to) {
    write_set_records_scalar(a, index, count, to);
}

#endif

}  // namespace pace
