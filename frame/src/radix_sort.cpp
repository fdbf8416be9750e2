#include "pace/frame/radix_sort.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <vector>

#include "pace/base/parallel.hpp"

namespace pace {

namespace {

// Below this many entries a block is not worth a task; blocks are fixed by size, not by thread
// count, so the work split (and the result) never depends on the machine.
constexpr std::size_t block_size = std::size_t(1) << 17;

// An LSD pass per digit of `digit_bits` bits, the digits starting at the lowest bit of
// `sorted_bits` (and holding only sorted bits). The digit width changes the passes, never the
// result: a stable sort's result is unique.
template <int digit_bits, class T, class Key>
int sort_by_digits(std::span<T> data, std::span<T> scratch, std::uint64_t sorted_bits, Key key_of) {
    constexpr std::size_t radix = std::size_t(1) << digit_bits;
    constexpr std::uint64_t digit_mask = radix - 1;
    const std::size_t n = data.size();
    if (n < 2 || sorted_bits == 0) return 0;
    // Which bits differ anywhere: digits whose bits never differ need no pass. Per block, then
    // combined in block order.
    const std::size_t blocks = (n + block_size - 1) / block_size;
    struct bits {
        std::uint64_t any = 0, all = ~0ull;
    };
    std::vector<bits> block_bits(blocks);
    parallel_for(std::size_t(0), blocks, [&](std::size_t blk) {
        bits acc;
        const std::size_t end = std::min(n, (blk + 1) * block_size);
        for (std::size_t i = blk * block_size; i < end; ++i) acc.any |= key_of(data[i]), acc.all &= key_of(data[i]);
        block_bits[blk] = acc;
    });
    bits b;
    for (const bits& x : block_bits) b.any |= x.any, b.all &= x.all;
    const std::uint64_t varying = (b.any ^ b.all) & sorted_bits;

    std::vector<std::uint32_t> counts(blocks * radix);  // block by block
    T* src = data.data();
    T* dst = scratch.data();
    int passes = 0;
    for (int shift = std::countr_zero(sorted_bits); shift < 64; shift += digit_bits) {
        if (((varying >> shift) & digit_mask) == 0) continue;
        auto digit = [&](const T& e) { return std::size_t(((key_of(e) & sorted_bits) >> shift) & digit_mask); };
        parallel_for(std::size_t(0), blocks, [&](std::size_t blk) {
            std::uint32_t* h = counts.data() + blk * radix;
            std::fill(h, h + radix, 0u);
            const std::size_t end = std::min(n, (blk + 1) * block_size);
            for (std::size_t i = blk * block_size; i < end; ++i) ++h[digit(src[i])];
        });
        // Exclusive prefix over digit-major, block-minor order: block k's digit d goes after
        // every smaller digit and after blocks < k with digit d, which keeps the sort stable.
        std::uint32_t offset = 0;
        for (std::size_t d = 0; d < radix; ++d)
            for (std::size_t blk = 0; blk < blocks; ++blk) {
                const std::uint32_t c = counts[blk * radix + d];
                counts[blk * radix + d] = offset;
                offset += c;
            }
        parallel_for(std::size_t(0), blocks, [&](std::size_t blk) {
            std::uint32_t* pos = counts.data() + blk * radix;
            const std::size_t end = std::min(n, (blk + 1) * block_size);
            for (std::size_t i = blk * block_size; i < end; ++i) dst[pos[digit(src[i])]++] = src[i];
        });
        std::swap(src, dst);
        ++passes;
    }
    if (src != data.data()) std::memcpy(data.data(), src, n * sizeof(T));
    return passes;
}

}  // namespace

int radix_sort(std::span<sort_entry> data, std::span<sort_entry> scratch) {
    return sort_by_digits<8>(data, scratch, ~0ull, [](const sort_entry& e) { return e.key; });
}

int radix_sort(std::span<std::uint64_t> data, std::span<std::uint64_t> scratch, std::uint64_t bits) {
    // Up to a few hundred thousand words (a frame's visible transforms), 12-bit digits: fewer
    // passes, and their 4096 counters and destinations stay in cache. Beyond, 8-bit digits.
    auto word = [](std::uint64_t k) { return k; };
    if (data.size() <= (std::size_t(1) << 18)) return sort_by_digits<12>(data, scratch, bits, word);
    return sort_by_digits<8>(data, scratch, bits, word);
}

}  // namespace pace
