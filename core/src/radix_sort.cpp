#include "pace/radix_sort.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <vector>

#include "pace/parallel.hpp"

namespace pace {

namespace {

// Below this many entries a block is not worth a task; blocks are fixed by size, not by thread
// count, so the work split (and the result) never depends on the machine.
constexpr std::size_t block_size = 1 << 16;

using histogram = std::array<std::uint32_t, 256>;

template <class T, class Key>
int sort_by_digits(std::span<T> data, std::span<T> scratch, std::uint64_t sorted_bits, Key key_of) {
    const std::size_t n = data.size();
    if (n < 2) return 0;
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

    std::vector<histogram> counts(blocks);
    T* src = data.data();
    T* dst = scratch.data();
    int passes = 0;
    for (int shift = 0; shift < 64; shift += 8) {
        if (((varying >> shift) & 0xff) == 0) continue;
        parallel_for(std::size_t(0), blocks, [&](std::size_t blk) {
            histogram& h = counts[blk];
            h.fill(0);
            const std::size_t end = std::min(n, (blk + 1) * block_size);
            for (std::size_t i = blk * block_size; i < end; ++i) ++h[(key_of(src[i]) >> shift) & 0xff];
        });
        // Exclusive prefix over digit-major, block-minor order: block k's digit d goes after
        // every smaller digit and after blocks < k with digit d, which keeps the sort stable.
        std::uint32_t offset = 0;
        for (std::size_t d = 0; d < 256; ++d)
            for (std::size_t blk = 0; blk < blocks; ++blk) {
                const std::uint32_t c = counts[blk][d];
                counts[blk][d] = offset;
                offset += c;
            }
        parallel_for(std::size_t(0), blocks, [&](std::size_t blk) {
            histogram& pos = counts[blk];
            const std::size_t end = std::min(n, (blk + 1) * block_size);
            for (std::size_t i = blk * block_size; i < end; ++i) dst[pos[(key_of(src[i]) >> shift) & 0xff]++] = src[i];
        });
        std::swap(src, dst);
        ++passes;
    }
    if (src != data.data()) std::memcpy(data.data(), src, n * sizeof(T));
    return passes;
}

}  // namespace

int radix_sort(std::span<sort_entry> data, std::span<sort_entry> scratch) {
    return sort_by_digits(data, scratch, ~0ull, [](const sort_entry& e) { return e.key; });
}

int radix_sort(std::span<std::uint64_t> data, std::span<std::uint64_t> scratch, std::uint64_t bits) {
    return sort_by_digits(data, scratch, bits, [](std::uint64_t k) { return k; });
}

}  // namespace pace
