/// \file
/// Walking a byte mask (one byte per element, nonzero where the element takes part) by its set
/// bytes: sixty-four bytes at a time as bits, so that a mask of mixed bytes costs no branch
/// per byte, only one per set byte.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pace {

/// The nonzero bytes of mask[0, 64) as bits, byte k in bit k.
inline std::uint64_t nonzero_bits(const std::uint8_t* mask) {
#if defined(__SSE2__)
    const __m128i zero = _mm_setzero_si128();
    std::uint64_t zeros = 0;
    for (int k = 0; k < 4; ++k) {
        const __m128i bytes = _mm_loadu_si128(reinterpret_cast<const __m128i*>(mask + 16 * k));
        zeros |= std::uint64_t(std::uint32_t(_mm_movemask_epi8(_mm_cmpeq_epi8(bytes, zero)))) << (16 * k);
    }
    return ~zeros;
#else
    std::uint64_t bits = 0;
    for (int k = 0; k < 64; ++k) bits |= std::uint64_t(mask[k] != 0) << k;
    return bits;
#endif
}

/// Calls f(i) for every i in [begin, end) with mask[i] nonzero, in increasing order.
template <class F>
void for_each_nonzero(const std::uint8_t* mask, std::size_t begin, std::size_t end, F&& f) {
    std::size_t i = begin;
    for (; i + 64 <= end; i += 64)
        for (std::uint64_t bits = nonzero_bits(mask + i); bits != 0; bits &= bits - 1) f(i + std::size_t(std::countr_zero(bits)));
    for (; i < end; ++i)
        if (mask[i]) f(i);
}

}  // namespace pace
