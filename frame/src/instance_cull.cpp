#include "instance_cull.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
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

void cull_instances(const instance_cull_view& view, const glm::vec3* positions, const glm::quat* rotations,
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

#else

void cull_instances(const instance_cull_view& view, const glm::vec3* positions, const glm::quat* rotations,
                    const float* scales, std::size_t count, std::uint8_t* mask, float* depth01, float* pixels) {
    cull_instances_scalar(view, positions, rotations, scales, count, mask, depth01, pixels);
}

#endif

}  // namespace pace
