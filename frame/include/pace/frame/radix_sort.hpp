/// \file
/// LSD radix sort of (key, submission index) pairs, 8 bits per pass, parallel across TBB threads:
/// each block counts its digits, one prefix sum over (digit, block) gives every block its place,
/// and each block scatters its own elements in order. The sort is stable, so with entries in
/// submission order equal keys stay in submission order, and the result is the same for any
/// number of threads. Digits that are equal in every key are skipped.
#pragma once

#include <cstdint>
#include <span>

namespace pace {

/// A sort key and the job it orders.
struct sort_entry {
    std::uint64_t key{};  ///< the 64-bit sort key
    std::uint32_t seq{};  ///< submission index
    std::uint32_t pad = 0;  ///< keeps the entry 16 bytes
};

/// Sorts `data` by key (stable); `scratch` must be as large as `data`. Returns the number of
/// digit passes made (0..8).
int radix_sort(std::span<sort_entry> data, std::span<sort_entry> scratch);

/// Sorts 64-bit words by the bits of `bits` alone (stable, so the other bits keep their order:
/// a key in the high bits and an index in the low ones sorts by key, ties in index order).
int radix_sort(std::span<std::uint64_t> data, std::span<std::uint64_t> scratch, std::uint64_t bits);

}  // namespace pace
