#include "crowd_walkers.hpp"

#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pace::pacemark {

namespace {

// The step of one agent; step_walkers does four at a time the same way, value for value.
inline void step_agent(std::size_t i, const float* in, float* out, float half, std::uint32_t fade_steps, std::uint8_t fade,
                       float* vx, float* vz, const std::uint32_t* walk, const std::uint32_t* period, std::uint32_t* cycle,
                       std::uint8_t* events) {
    const std::uint32_t next = cycle[i] + 1;
    const std::uint32_t at = next == period[i] ? 0u : next;
    cycle[i] = at;
    const bool walking = at < walk[i];
    const float x = in[3 * i], y = in[3 * i + 1], z = in[3 * i + 2];
    const float nx = walking ? x + vx[i] : x, nz = walking ? z + vz[i] : z;
    out[3 * i] = nx;
    out[3 * i + 1] = y;
    out[3 * i + 2] = nz;
    const bool turn_x = walking & (((nx > half) & (vx[i] > 0)) | ((nx < -half) & (vx[i] < 0)));
    const bool turn_z = walking & (((nz > half) & (vz[i] > 0)) | ((nz < -half) & (vz[i] < 0)));
    if (turn_x) vx[i] = -vx[i];
    if (turn_z) vz[i] = -vz[i];
    // Within fade_steps of setting off or of stopping (at - walk wraps below the walk).
    const bool changing = (at < fade_steps) | (at - walk[i] < fade_steps);
    events[i] = std::uint8_t(((turn_x | turn_z) ? walker_events::turned : 0) | (changing ? fade : 0));
}

}  // namespace

void step_walkers_scalar(walkers& w, std::size_t first, std::size_t last, const glm::vec3* from, glm::vec3* to,
                         float half, std::uint32_t fade_steps) {
    const std::uint8_t fade = fade_steps > 0 ? walker_events::fading : 0;
    for (std::size_t i = first; i < last; ++i)
        step_agent(i, &from->x, &to->x, half, fade_steps, fade, w.vx.data(), w.vz.data(), w.walk.data(), w.period.data(),
                   w.cycle.data(), w.events.data());
}

void step_walkers(walkers& w, std::size_t first, std::size_t last, const glm::vec3* from, glm::vec3* to, float half,
                  std::uint32_t fade_steps) {
    // The schedule moves on a step, walking agents move by their velocity (standing ones stay),
    // one past the border has the velocity's component reflected, and what needs more is
    // flagged: four agents at a time in vector registers, the rest one by one.
    float* vx = w.vx.data();
    float* vz = w.vz.data();
    const std::uint32_t* walk = w.walk.data();
    const std::uint32_t* period = w.period.data();
    std::uint32_t* cycle = w.cycle.data();
    std::uint8_t* events = w.events.data();
    const float* in = &from->x;
    float* out = &to->x;
    const std::uint8_t fade = fade_steps > 0 ? walker_events::fading : 0;
    std::size_t i = first;
#if defined(__SSE2__)
    const __m128i one = _mm_set1_epi32(1), bias = _mm_set1_epi32(std::int32_t(0x80000000u));
    const __m128i fades = _mm_set1_epi32(std::int32_t(fade_steps)), biased_fades = _mm_xor_si128(fades, bias);
    const __m128i turned_bits = _mm_set1_epi32(walker_events::turned), fade_bits = _mm_set1_epi32(fade);
    const __m128 limit = _mm_set1_ps(half), neg_limit = _mm_set1_ps(-half), zero = _mm_setzero_ps();
    const __m128 sign = _mm_set1_ps(-0.0f);
    // The lanes of the three position vectors that hold a y (kept as loaded).
    const __m128 keep_a = _mm_castsi128_ps(_mm_set_epi32(0, 0, -1, 0)), keep_b = _mm_castsi128_ps(_mm_set_epi32(-1, 0, 0, -1));
    const __m128 keep_c = _mm_castsi128_ps(_mm_set_epi32(0, -1, 0, 0));
    for (; i + 4 <= last; i += 4) {
        const __m128i next = _mm_add_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(cycle + i)), one);
        const __m128i steps = _mm_loadu_si128(reinterpret_cast<const __m128i*>(walk + i));
        const __m128i at = _mm_andnot_si128(_mm_cmpeq_epi32(next, _mm_loadu_si128(reinterpret_cast<const __m128i*>(period + i))), next);
        _mm_storeu_si128(reinterpret_cast<__m128i*>(cycle + i), at);
        const __m128 walking = _mm_castsi128_ps(_mm_cmplt_epi32(at, steps));  // schedules are below 2^31 steps
        // Four positions, x0 y0 z0 x1 | y1 z1 x2 y2 | z2 x3 y3 z3: their x and z.
        const __m128 a = _mm_loadu_ps(in + 3 * i), b = _mm_loadu_ps(in + 3 * i + 4), c = _mm_loadu_ps(in + 3 * i + 8);
        const __m128 x = _mm_shuffle_ps(a, _mm_shuffle_ps(b, c, _MM_SHUFFLE(1, 1, 2, 2)), _MM_SHUFFLE(2, 0, 3, 0));
        const __m128 z = _mm_shuffle_ps(_mm_shuffle_ps(a, b, _MM_SHUFFLE(1, 1, 2, 2)), c, _MM_SHUFFLE(3, 0, 2, 0));
        const __m128 v0 = _mm_loadu_ps(vx + i), v1 = _mm_loadu_ps(vz + i);
        const __m128 nx = _mm_or_ps(_mm_and_ps(walking, _mm_add_ps(x, v0)), _mm_andnot_ps(walking, x));
        const __m128 nz = _mm_or_ps(_mm_and_ps(walking, _mm_add_ps(z, v1)), _mm_andnot_ps(walking, z));
        // Back in place: the new x and z where the loads had them, the ys as loaded.
        auto pick = [](__m128 keep, __m128 from, __m128 put) { return _mm_or_ps(_mm_and_ps(keep, from), _mm_andnot_ps(keep, put)); };
        const __m128 t0 = _mm_shuffle_ps(nx, nz, _MM_SHUFFLE(0, 0, 1, 0));  // x0 x1 z0 z0
        const __m128 t1 = _mm_shuffle_ps(nz, nx, _MM_SHUFFLE(2, 2, 1, 1));  // z1 z1 x2 x2
        const __m128 t2 = _mm_shuffle_ps(nz, nx, _MM_SHUFFLE(3, 3, 3, 2));  // z2 z3 x3 x3
        _mm_storeu_ps(out + 3 * i, pick(keep_a, a, _mm_shuffle_ps(t0, t0, _MM_SHUFFLE(1, 2, 0, 0))));
        _mm_storeu_ps(out + 3 * i + 4, pick(keep_b, b, t1));
        _mm_storeu_ps(out + 3 * i + 8, pick(keep_c, c, _mm_shuffle_ps(t2, t2, _MM_SHUFFLE(1, 0, 2, 0))));
        auto turns = [&](__m128 p, __m128 v) {
            const __m128 out_high = _mm_and_ps(_mm_cmpgt_ps(p, limit), _mm_cmpgt_ps(v, zero));
            const __m128 out_low = _mm_and_ps(_mm_cmplt_ps(p, neg_limit), _mm_cmplt_ps(v, zero));
            return _mm_and_ps(walking, _mm_or_ps(out_high, out_low));
        };
        const __m128 tx = turns(nx, v0), tz = turns(nz, v1);
        if (_mm_movemask_ps(_mm_or_ps(tx, tz))) {  // rare: the velocities' lines stay clean otherwise
            _mm_storeu_ps(vx + i, _mm_xor_ps(v0, _mm_and_ps(tx, sign)));
            _mm_storeu_ps(vz + i, _mm_xor_ps(v1, _mm_and_ps(tz, sign)));
        }
        const __m128i since_walk = _mm_xor_si128(_mm_sub_epi32(at, steps), bias);  // unsigned compare, biased
        const __m128i changing = _mm_or_si128(_mm_cmplt_epi32(at, fades), _mm_cmplt_epi32(since_walk, biased_fades));
        const __m128i ev = _mm_or_si128(_mm_and_si128(_mm_castps_si128(_mm_or_ps(tx, tz)), turned_bits),
                                        _mm_and_si128(changing, fade_bits));
        const __m128i bytes = _mm_packus_epi16(_mm_packs_epi32(ev, ev), _mm_packs_epi32(ev, ev));
        const auto word = std::uint32_t(_mm_cvtsi128_si32(bytes));
        std::memcpy(events + i, &word, 4);
    }
#endif
    for (; i < last; ++i) step_agent(i, in, out, half, fade_steps, fade, vx, vz, walk, period, cycle, events);
}

}  // namespace pace::pacemark
