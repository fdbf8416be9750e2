#include "level_pick.hpp"

#include <algorithm>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pace {

void pick_levels_scalar(const lod_thresholds& th, bool lod, std::uint32_t variants, const float* pixels,
                        const std::uint8_t* mask, const std::uint8_t* variant, std::size_t count, std::uint8_t* levels,
                        std::uint16_t* combination) {
    for (std::size_t k = 0; k < count; ++k) {
        if (!mask[k]) {
            combination[k] = no_combination;
            continue;
        }
        const std::uint8_t level = lod ? th.select(pixels[k], levels[k]) : 0;
        levels[k] = level;
        combination[k] = std::uint16_t(level * variants + std::min<std::uint32_t>(variant[k], variants - 1));
    }
}

void count_combinations(const std::uint16_t* combination, std::size_t count, std::uint32_t combinations,
                        std::uint32_t* counts) {
    std::size_t k = 0;
#if defined(__SSE2__)
    // Few combinations (the usual: levels times variants): each one's matches counted eight
    // lanes a step, instead of an increment per instance that waits on the one before.
    if (combinations <= 16) {
        const __m128i ones = _mm_set1_epi16(1);  // for the horizontal sum
        while (count - k >= 8) {
            const std::size_t steps = std::min<std::size_t>((count - k) / 8, 4096);  // each 16-bit lane adds at most 1 a step
            for (std::uint32_t c = 0; c < combinations; ++c) {
                const __m128i want = _mm_set1_epi16(std::int16_t(c));
                __m128i sum = _mm_setzero_si128();
                for (std::size_t s = 0; s < steps; ++s) {
                    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(combination + k + 8 * s));
                    sum = _mm_sub_epi16(sum, _mm_cmpeq_epi16(v, want));  // -1 per match
                }
                sum = _mm_madd_epi16(sum, ones);  // four 32-bit sums
                sum = _mm_add_epi32(sum, _mm_shuffle_epi32(sum, _MM_SHUFFLE(1, 0, 3, 2)));
                sum = _mm_add_epi32(sum, _mm_shuffle_epi32(sum, _MM_SHUFFLE(2, 3, 0, 1)));
                counts[c] += std::uint32_t(_mm_cvtsi128_si32(sum));
            }
            k += 8 * steps;
        }
    }
#endif
    for (; k < count; ++k)
        if (combination[k] < combinations) ++counts[combination[k]];
}

#if defined(__SSE2__)

void pick_levels(const lod_thresholds& th, bool lod, std::uint32_t variants, const float* pixels, const std::uint8_t* mask,
                 const std::uint8_t* variant, std::size_t count, std::uint8_t* levels, std::uint16_t* combination) {
    // The thresholds the walks compare with, formed as select forms them; none without LOD (one level).
    const std::uint32_t steps = lod ? th.count - 1 : 0;
    __m128 plain[max_lod_levels], finer[max_lod_levels], coarser[max_lod_levels];
    for (std::uint32_t t = 0; t < steps; ++t) {
        plain[t] = _mm_set1_ps(th.min_pixels[t]);
        finer[t] = _mm_set1_ps(th.min_pixels[t] * (1.0f + th.hysteresis));
        coarser[t] = _mm_set1_ps(th.min_pixels[t] * (1.0f - th.hysteresis));
    }
    const __m128i zero = _mm_setzero_si128(), last = _mm_set1_epi16(std::int16_t(steps));
    const __m128i factor = _mm_set1_epi16(std::int16_t(variants)), top_variant = _mm_set1_epi16(std::int16_t(variants - 1));
    std::size_t k = 0;
    for (; k + 8 <= count; k += 8) {
        // Per instance, the thresholds its size is below (0 and -1 lanes subtracted), in 16 bits.
        auto below = [&](const __m128* thresholds) {
            __m128i lo = zero, hi = zero;
            const __m128 a = _mm_loadu_ps(pixels + k), b = _mm_loadu_ps(pixels + k + 4);
            for (std::uint32_t t = 0; t < steps; ++t) {
                lo = _mm_sub_epi32(lo, _mm_castps_si128(_mm_cmplt_ps(a, thresholds[t])));
                hi = _mm_sub_epi32(hi, _mm_castps_si128(_mm_cmplt_ps(b, thresholds[t])));
            }
            return _mm_packs_epi32(lo, hi);
        };
        const __m128i previous = _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(levels + k)), zero);
        const __m128i walked = _mm_max_epi16(_mm_min_epi16(previous, below(finer)), below(coarser));
        const __m128i first = _mm_cmpgt_epi16(previous, last);  // not drawn before (no_level, or past the levels)
        const __m128i level = _mm_or_si128(_mm_and_si128(first, below(plain)), _mm_andnot_si128(first, walked));
        const __m128i hidden =
            _mm_cmpeq_epi16(_mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(mask + k)), zero), zero);
        const __m128i kept = _mm_or_si128(_mm_and_si128(hidden, previous), _mm_andnot_si128(hidden, level));
        _mm_storel_epi64(reinterpret_cast<__m128i*>(levels + k), _mm_packus_epi16(kept, kept));
        const __m128i v = _mm_min_epi16(_mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(variant + k)), zero),
                                        top_variant);
        const __m128i c = _mm_or_si128(hidden, _mm_add_epi16(_mm_mullo_epi16(level, factor), v));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(combination + k), c);
    }
    pick_levels_scalar(th, lod, variants, pixels + k, mask + k, variant + k, count - k, levels + k, combination + k);
}

#else

void pick_levels(const lod_thresholds& th, bool lod, std::uint32_t variants, const float* pixels, const std::uint8_t* mask,
                 const std::uint8_t* variant, std::size_t count, std::uint8_t* levels, std::uint16_t* combination) {
    pick_levels_scalar(th, lod, variants, pixels, mask, variant, count, levels, combination);
}

#endif

}  // namespace pace
