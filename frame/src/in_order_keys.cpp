#include "in_order_keys.hpp"

#include <bit>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace pace {

#if defined(__x86_64__)

bool has_key_sixteen() {
    static const bool avx512 = __builtin_cpu_supports("avx512f");
    return avx512;
}

// GCC 12 warns of the intrinsics' own _mm512_undefined_epi32 (a known false positive).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
__attribute__((target("avx512f"))) bool key_sixteen(const in_order_table& table, const std::uint8_t* mask,
                                                     const std::uint16_t* combination, std::size_t first,
                                                     std::uint64_t* sources, std::size_t& v, std::uint32_t*& next0,
                                                     std::uint32_t*& next1) {
    const __m128i bytes = _mm_loadu_si128(reinterpret_cast<const __m128i*>(mask + first));
    const auto visible = __mmask16(~_mm_movemask_epi8(_mm_cmpeq_epi8(bytes, _mm_setzero_si128())));
    if (!visible) return true;
    // Each lane's group (the invisible lanes' numbers are no_combination: masked off).
    const __m512i number = _mm512_cvtepu16_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(combination + first)));
    const __m512i group = _mm512_permutexvar_epi32(number, _mm512_loadu_si512(table.group));
    if (_mm512_mask_cmpgt_epu32_mask(visible, group, _mm512_set1_epi32(1))) return false;
    const __mmask16 second = _mm512_mask_cmpeq_epi32_mask(visible, group, _mm512_set1_epi32(1));
    const auto firsts = __mmask16(visible & ~second);
    // The visible lanes' entries are v, v + 1, ... in lane order: each group's, compressed.
    const __m512i lanes = _mm512_set_epi32(15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0);
    const __m512i places = _mm512_maskz_expand_epi32(visible, _mm512_add_epi32(lanes, _mm512_set1_epi32(std::int32_t(v))));
    const int in_first = std::popcount(unsigned(firsts)), in_second = std::popcount(unsigned(second));
    _mm512_mask_storeu_epi32(next0, __mmask16((1u << in_first) - 1), _mm512_maskz_compress_epi32(firsts, places));
    _mm512_mask_storeu_epi32(next1, __mmask16((1u << in_second) - 1), _mm512_maskz_compress_epi32(second, places));
    next0 += in_first;
    next1 += in_second;
    // Their sources, eight lanes of 64 bits at a time.
    const __m512i low = _mm512_loadu_si512(table.source), high = _mm512_loadu_si512(table.source + 8);
    const __m512i eight = _mm512_set_epi64(7, 6, 5, 4, 3, 2, 1, 0);
    for (int half = 0; half < 2; ++half) {
        const auto m = __mmask8(visible >> (8 * half));
        const __m512i word = _mm512_permutex2var_epi64(
            low, _mm512_cvtepu16_epi64(_mm_loadu_si128(reinterpret_cast<const __m128i*>(combination + first + 8 * half))), high);
        const __m512i index = _mm512_slli_epi64(_mm512_add_epi64(eight, _mm512_set1_epi64(std::int64_t(first + 8 * half))), 2);
        const int count = std::popcount(unsigned(m));
        _mm512_mask_storeu_epi64(sources + v, __mmask8((1u << count) - 1), _mm512_maskz_compress_epi64(m, _mm512_or_si512(word, index)));
        v += std::size_t(count);
    }
    return true;
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#else

bool has_key_sixteen() { return false; }

bool key_sixteen(const in_order_table&, const std::uint8_t*, const std::uint16_t*, std::size_t, std::uint64_t*, std::size_t&,
                 std::uint32_t*&, std::uint32_t*&) {
    return false;
}

#endif

}  // namespace pace
