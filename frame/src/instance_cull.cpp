#include "instance_cull.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace pace {

namespace {

// One instance: p + q * (centre * s) as glm rotates by a quaternion (v + (uv * w + uuv) * 2,
// uv = cross(q.xyz, v), uuv = cross(q.xyz, uv)), then the sphere against the planes as
// cull_spheres tests it, and the distance as glm::length measures it.
void cull_one(const instance_cull_view& view, const glm::vec3& p, const glm::quat& q, float s, std::uint8_t& mask,
              float& depth01, float& pixels) {
    const float vx = view.centre.x * s, vy = view.centre.y * s, vz = view.centre.z * s;
    const float ux = q.y * vz - vy * q.z, uy = q.z * vx - vz * q.x, uz = q.x * vy - vx * q.y;
    const float wx = q.y * uz - uy * q.z, wy = q.z * ux - uz * q.x, wz = q.x * uy - ux * q.y;
    const float x = p.x + (vx + (ux * q.w + wx) * 2.0f);
    const float y = p.y + (vy + (uy * q.w + wy) * 2.0f);
    const float z = p.z + (vz + (uz * q.w + wz) * 2.0f);
    const float r = view.radius * s;
    bool inside = true;
    for (const plane& pl : view.planes) inside &= pl.normal.x * x + pl.normal.y * y + pl.normal.z * z + pl.d >= -r;
    mask = std::uint8_t(inside);
    const float dx = x - view.eye.x, dy = y - view.eye.y, dz = z - view.eye.z;
    const float distance = std::sqrt(dx * dx + dy * dy + dz * dz);
    depth01 = distance * view.inv_far;
    pixels = r * view.lod_scale / (view.perspective ? std::max(distance, 1e-6f) : 1.0f);
}

}  // namespace

void cull_instances_scalar(const instance_cull_view& view, const glm::vec3* positions, const glm::quat* rotations,
                           const float* scales, std::size_t count, std::uint8_t* mask, float* depth01, float* pixels) {
    for (std::size_t k = 0; k < count; ++k) cull_one(view, positions[k], rotations[k], scales[k], mask[k], depth01[k], pixels[k]);
}

#if defined(__SSE2__)

#if defined(__x86_64__) || defined(__i386__)
#define PACE_CULL_AVX2 1

namespace {

// Two 128-bit loads, instances 0-3 in the low half and 4-7 in the high one: the shuffles
// below work within each half, as the four-at-a-time path does in its one register.
__attribute__((target("avx2"))) inline __m256 halves(const float* lo, const float* hi) {
    return _mm256_set_m128(_mm_loadu_ps(hi), _mm_loadu_ps(lo));
}

// Eight instances a step where the processor has AVX2 (256-bit registers; the same operations
// as the four-at-a-time path, lane for lane, so the same bits). Returns how many it did.
__attribute__((target("avx2"))) std::size_t cull_eight_at_a_time(const instance_cull_view& view, const glm::vec3* positions,
                                                                  const glm::quat* rotations, const float* scales,
                                                                  std::size_t count, std::uint8_t* mask, float* depth01,
                                                                  float* pixels) {
    const __m256 cx = _mm256_set1_ps(view.centre.x), cy = _mm256_set1_ps(view.centre.y), cz = _mm256_set1_ps(view.centre.z);
    const __m256 radius = _mm256_set1_ps(view.radius), two = _mm256_set1_ps(2.0f);
    const __m256 ex = _mm256_set1_ps(view.eye.x), ey = _mm256_set1_ps(view.eye.y), ez = _mm256_set1_ps(view.eye.z);
    const __m256 inv_far = _mm256_set1_ps(view.inv_far), lod_scale = _mm256_set1_ps(view.lod_scale);
    const __m256 near_limit = _mm256_set1_ps(1e-6f), sign = _mm256_set1_ps(-0.0f);
    const __m128i low_bits = _mm_set1_epi8(1);
    __m256 nx[6], ny[6], nz[6], nd[6];
    for (int k = 0; k < 6; ++k) {
        nx[k] = _mm256_set1_ps(view.planes[k].normal.x), ny[k] = _mm256_set1_ps(view.planes[k].normal.y);
        nz[k] = _mm256_set1_ps(view.planes[k].normal.z), nd[k] = _mm256_set1_ps(view.planes[k].d);
    }
    std::size_t k = 0;
    for (; k + 8 <= count; k += 8) {
        __m256 qx = halves(&rotations[k].x, &rotations[k + 4].x), qy = halves(&rotations[k + 1].x, &rotations[k + 5].x);
        __m256 qz = halves(&rotations[k + 2].x, &rotations[k + 6].x), qw = halves(&rotations[k + 3].x, &rotations[k + 7].x);
        {  // the four-by-four transpose in each half
            const __m256 t0 = _mm256_unpacklo_ps(qx, qy), t1 = _mm256_unpacklo_ps(qz, qw);
            const __m256 t2 = _mm256_unpackhi_ps(qx, qy), t3 = _mm256_unpackhi_ps(qz, qw);
            qx = _mm256_shuffle_ps(t0, t1, _MM_SHUFFLE(1, 0, 1, 0)), qy = _mm256_shuffle_ps(t0, t1, _MM_SHUFFLE(3, 2, 3, 2));
            qz = _mm256_shuffle_ps(t2, t3, _MM_SHUFFLE(1, 0, 1, 0)), qw = _mm256_shuffle_ps(t2, t3, _MM_SHUFFLE(3, 2, 3, 2));
        }
        const float* pf = &positions[k].x;
        const __m256 a = halves(pf, pf + 12), b = halves(pf + 4, pf + 16), c = halves(pf + 8, pf + 20);
        const __m256 px = _mm256_shuffle_ps(a, _mm256_shuffle_ps(b, c, _MM_SHUFFLE(1, 1, 2, 2)), _MM_SHUFFLE(2, 0, 3, 0));
        const __m256 py = _mm256_shuffle_ps(_mm256_shuffle_ps(a, b, _MM_SHUFFLE(0, 0, 1, 1)),
                                            _mm256_shuffle_ps(b, c, _MM_SHUFFLE(2, 2, 3, 3)), _MM_SHUFFLE(2, 0, 2, 0));
        const __m256 pz = _mm256_shuffle_ps(_mm256_shuffle_ps(a, b, _MM_SHUFFLE(1, 1, 2, 2)), c, _MM_SHUFFLE(3, 0, 2, 0));
        const __m256 s = _mm256_loadu_ps(scales + k);
        const __m256 vx = _mm256_mul_ps(cx, s), vy = _mm256_mul_ps(cy, s), vz = _mm256_mul_ps(cz, s);
        const __m256 ux = _mm256_sub_ps(_mm256_mul_ps(qy, vz), _mm256_mul_ps(vy, qz));
        const __m256 uy = _mm256_sub_ps(_mm256_mul_ps(qz, vx), _mm256_mul_ps(vz, qx));
        const __m256 uz = _mm256_sub_ps(_mm256_mul_ps(qx, vy), _mm256_mul_ps(vx, qy));
        const __m256 wx = _mm256_sub_ps(_mm256_mul_ps(qy, uz), _mm256_mul_ps(uy, qz));
        const __m256 wy = _mm256_sub_ps(_mm256_mul_ps(qz, ux), _mm256_mul_ps(uz, qx));
        const __m256 wz = _mm256_sub_ps(_mm256_mul_ps(qx, uy), _mm256_mul_ps(ux, qy));
        const __m256 x = _mm256_add_ps(px, _mm256_add_ps(vx, _mm256_mul_ps(_mm256_add_ps(_mm256_mul_ps(ux, qw), wx), two)));
        const __m256 y = _mm256_add_ps(py, _mm256_add_ps(vy, _mm256_mul_ps(_mm256_add_ps(_mm256_mul_ps(uy, qw), wy), two)));
        const __m256 z = _mm256_add_ps(pz, _mm256_add_ps(vz, _mm256_mul_ps(_mm256_add_ps(_mm256_mul_ps(uz, qw), wz), two)));
        const __m256 r = _mm256_mul_ps(radius, s);
        const __m256 minus_r = _mm256_xor_ps(r, sign);
        __m256 inside = _mm256_castsi256_ps(_mm256_set1_epi32(-1));
        for (int p = 0; p < 6; ++p) {
            const __m256 dist = _mm256_add_ps(
                _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(nx[p], x), _mm256_mul_ps(ny[p], y)), _mm256_mul_ps(nz[p], z)), nd[p]);
            inside = _mm256_and_ps(inside, _mm256_cmp_ps(dist, minus_r, _CMP_GE_OS));  // as _mm_cmpge_ps: false for NaN
        }
        const __m128i lanes = _mm_packs_epi32(_mm_castps_si128(_mm256_castps256_ps128(inside)),
                                              _mm_castps_si128(_mm256_extractf128_ps(inside, 1)));
        _mm_storel_epi64(reinterpret_cast<__m128i*>(mask + k), _mm_and_si128(_mm_packs_epi16(lanes, lanes), low_bits));
        const __m256 dx = _mm256_sub_ps(x, ex), dy = _mm256_sub_ps(y, ey), dz = _mm256_sub_ps(z, ez);
        const __m256 distance =
            _mm256_sqrt_ps(_mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_mul_ps(dy, dy)), _mm256_mul_ps(dz, dz)));
        _mm256_storeu_ps(depth01 + k, _mm256_mul_ps(distance, inv_far));
        const __m256 over = view.perspective ? _mm256_max_ps(near_limit, distance) : _mm256_set1_ps(1.0f);
        _mm256_storeu_ps(pixels + k, _mm256_div_ps(_mm256_mul_ps(r, lod_scale), over));
    }
    return k;
}

}  // namespace

#endif

void cull_instances_sse2(const instance_cull_view& view, const glm::vec3* positions, const glm::quat* rotations,
                    const float* scales, std::size_t count, std::uint8_t* mask, float* depth01, float* pixels) {
    static_assert(sizeof(glm::vec3) == 12 && sizeof(glm::quat) == 16, "packed vec3 and quat (x y z w)");
    const __m128 cx = _mm_set1_ps(view.centre.x), cy = _mm_set1_ps(view.centre.y), cz = _mm_set1_ps(view.centre.z);
    const __m128 radius = _mm_set1_ps(view.radius), two = _mm_set1_ps(2.0f);
    const __m128 ex = _mm_set1_ps(view.eye.x), ey = _mm_set1_ps(view.eye.y), ez = _mm_set1_ps(view.eye.z);
    const __m128 inv_far = _mm_set1_ps(view.inv_far), lod_scale = _mm_set1_ps(view.lod_scale);
    const __m128 near_limit = _mm_set1_ps(1e-6f);
    const __m128i low_bits = _mm_set1_epi8(1);
    __m128 nx[6], ny[6], nz[6], nd[6];
    for (int k = 0; k < 6; ++k) {
        nx[k] = _mm_set1_ps(view.planes[k].normal.x), ny[k] = _mm_set1_ps(view.planes[k].normal.y);
        nz[k] = _mm_set1_ps(view.planes[k].normal.z), nd[k] = _mm_set1_ps(view.planes[k].d);
    }
    std::size_t k = 0;
    for (; k + 4 <= count; k += 4) {
        // Four rotations, transposed to x, y, z, w; four positions (twelve floats) to x, y, z.
        __m128 qx = _mm_loadu_ps(&rotations[k].x), qy = _mm_loadu_ps(&rotations[k + 1].x);
        __m128 qz = _mm_loadu_ps(&rotations[k + 2].x), qw = _mm_loadu_ps(&rotations[k + 3].x);
        _MM_TRANSPOSE4_PS(qx, qy, qz, qw);
        const float* pf = &positions[k].x;  // x0 y0 z0 x1 | y1 z1 x2 y2 | z2 x3 y3 z3
        const __m128 a = _mm_loadu_ps(pf), b = _mm_loadu_ps(pf + 4), c = _mm_loadu_ps(pf + 8);
        const __m128 px = _mm_shuffle_ps(a, _mm_shuffle_ps(b, c, _MM_SHUFFLE(1, 1, 2, 2)), _MM_SHUFFLE(2, 0, 3, 0));
        const __m128 py = _mm_shuffle_ps(_mm_shuffle_ps(a, b, _MM_SHUFFLE(0, 0, 1, 1)), _mm_shuffle_ps(b, c, _MM_SHUFFLE(2, 2, 3, 3)),
                                         _MM_SHUFFLE(2, 0, 2, 0));
        const __m128 pz = _mm_shuffle_ps(_mm_shuffle_ps(a, b, _MM_SHUFFLE(1, 1, 2, 2)), c, _MM_SHUFFLE(3, 0, 2, 0));
        const __m128 s = _mm_loadu_ps(scales + k);
        const __m128 vx = _mm_mul_ps(cx, s), vy = _mm_mul_ps(cy, s), vz = _mm_mul_ps(cz, s);
        const __m128 ux = _mm_sub_ps(_mm_mul_ps(qy, vz), _mm_mul_ps(vy, qz));
        const __m128 uy = _mm_sub_ps(_mm_mul_ps(qz, vx), _mm_mul_ps(vz, qx));
        const __m128 uz = _mm_sub_ps(_mm_mul_ps(qx, vy), _mm_mul_ps(vx, qy));
        const __m128 wx = _mm_sub_ps(_mm_mul_ps(qy, uz), _mm_mul_ps(uy, qz));
        const __m128 wy = _mm_sub_ps(_mm_mul_ps(qz, ux), _mm_mul_ps(uz, qx));
        const __m128 wz = _mm_sub_ps(_mm_mul_ps(qx, uy), _mm_mul_ps(ux, qy));
        const __m128 x = _mm_add_ps(px, _mm_add_ps(vx, _mm_mul_ps(_mm_add_ps(_mm_mul_ps(ux, qw), wx), two)));
        const __m128 y = _mm_add_ps(py, _mm_add_ps(vy, _mm_mul_ps(_mm_add_ps(_mm_mul_ps(uy, qw), wy), two)));
        const __m128 z = _mm_add_ps(pz, _mm_add_ps(vz, _mm_mul_ps(_mm_add_ps(_mm_mul_ps(uz, qw), wz), two)));
        const __m128 r = _mm_mul_ps(radius, s);
        const __m128 minus_r = _mm_xor_ps(r, _mm_set1_ps(-0.0f));
        __m128 inside = _mm_castsi128_ps(_mm_set1_epi32(-1));
        for (int p = 0; p < 6; ++p) {
            const __m128 dist = _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(nx[p], x), _mm_mul_ps(ny[p], y)), _mm_mul_ps(nz[p], z)), nd[p]);
            inside = _mm_and_ps(inside, _mm_cmpge_ps(dist, minus_r));
        }
        const __m128i lanes = _mm_packs_epi32(_mm_castps_si128(inside), _mm_castps_si128(inside));
        const auto bytes = std::uint32_t(_mm_cvtsi128_si32(_mm_and_si128(_mm_packs_epi16(lanes, lanes), low_bits)));
        std::memcpy(mask + k, &bytes, 4);  // 1 where inside, else 0
        const __m128 dx = _mm_sub_ps(x, ex), dy = _mm_sub_ps(y, ey), dz = _mm_sub_ps(z, ez);
        const __m128 distance = _mm_sqrt_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz)));
        // (std::max(distance, 1e-6f) below: max_ps(a, b) is a > b ? a : b, so the limit goes first.)
        _mm_storeu_ps(depth01 + k, _mm_mul_ps(distance, inv_far));
        const __m128 over = view.perspective ? _mm_max_ps(near_limit, distance) : _mm_set1_ps(1.0f);
        _mm_storeu_ps(pixels + k, _mm_div_ps(_mm_mul_ps(r, lod_scale), over));
    }
    cull_instances_scalar(view, positions + k, rotations + k, scales + k, count - k, mask + k, depth01 + k, pixels + k);
}

void cull_instances(const instance_cull_view& view, const glm::vec3* positions, const glm::quat* rotations,
                    const float* scales, std::size_t count, std::uint8_t* mask, float* depth01, float* pixels) {
    std::size_t k = 0;
#if defined(PACE_CULL_AVX2)
    static const bool avx2 = __builtin_cpu_supports("avx2");
    if (avx2) k = cull_eight_at_a_time(view, positions, rotations, scales, count, mask, depth01, pixels);
#endif
    cull_instances_sse2(view, positions + k, rotations + k, scales + k, count - k, mask + k, depth01 + k, pixels + k);
}

#else

void cull_instances_sse2(const instance_cull_view& view, const glm::vec3* positions, const glm::quat* rotations,
                         const float* scales, std::size_t count, std::uint8_t* mask, float* depth01, float* pixels) {
    cull_instances_scalar(view, positions, rotations, scales, count, mask, depth01, pixels);
}

void cull_instances(const instance_cull_view& view, const glm::vec3* positions, const glm::quat* rotations,
                    const float* scales, std::size_t count, std::uint8_t* mask, float* depth01, float* pixels) {
    cull_instances_scalar(view, positions, rotations, scales, count, mask, depth01, pixels);
}

#endif

}  // namespace pace
