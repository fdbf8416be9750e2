#include "pace/radix_sort.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <vector>

namespace pace {

namespace {

// Below this many entries a block is not worth a task; blocks are fixed by size, not by thread
// count, so the work split (and the result) never depends on the machine.
constexpr std::size_t block_size = 1 << 16;

using histogram = std::array<std::uint32_t, 256>;

}  // namespace

int radix_sort(std::span<sort_entry> data, std::span<sort_entry> scratch) {
    const std::size_t n = data.size();
    if (n < 2) return 0;
    // Which bits differ anywhere: digits whose bits never differ need no pass.
    struct bits {
        std::uint64_t any = 0, all = ~0ull;
    };
    const bits b = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, n, block_size), bits{},
        [&](const tbb::blocked_range<std::size_t>& r, bits acc) {
            for (std::size_t i = r.begin(); i < r.end(); ++i) acc.any |= data[i].key, acc.all &= data[i].key;
            return acc;
        },
        [](bits x, bits y) { return bits{x.any | y.any, x.all & y.all}; });
    const std::uint64_t varying = b.any ^ b.all;

    const std::size_t blocks = (n + block_size - 1) / block_size;
    std::vector<histogram> counts(blocks);
    sort_entry* src = data.data();
    sort_entry* dst = scratch.data();
    int passes = 0;
    for (int shift = 0; shift < 64; shift += 8) {
        if (((varying >> shift) & 0xff) == 0) continue;
        tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t blk) {
            histogram& h = counts[blk];
            h.fill(0);
            const std::size_t end = std::min(n, (blk + 1) * block_size);
            for (std::size_t i = blk * block_size; i < end; ++i) ++h[(src[i].key >> shift) & 0xff];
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
        tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t blk) {
            histogram& pos = counts[blk];
            const std::size_t end = std::min(n, (blk + 1) * block_size);
            for (std::size_t i = blk * block_size; i < end; ++i) dst[pos[(src[i].key >> shift) & 0xff]++] = src[i];
        });
        std::swap(src, dst);
        ++passes;
    }
    if (src != data.data()) std::memcpy(data.data(), src, n * sizeof(sort_entry));
    return passes;
}

}  // namespace pace
