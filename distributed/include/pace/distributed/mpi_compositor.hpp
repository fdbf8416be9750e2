/// \file
/// A frame composited across ranks (sort-last and sort-first over MPI), the same rules as
/// composite.hpp's in one process, so the frame on rank 0 equals the one-process frame to the bit.
/// 
/// Sort-last, a power of two ranks: binary swap. In round k each rank pairs with rank ^ 2^k,
/// keeps one half of the pixels it holds and sends the other, and merges the half it receives
/// (depth_merge; the partner wins ties when it is the lower rank: after round k each rank's
/// pixels hold an aligned block of 2^(k+1) ranks, so the lower partner's block holds the lower
/// indices). After log2(N) rounds each rank holds 1/N of the frame composited; rank 0 gathers.
/// Any other count: direct send. Rank j owns the j-th of N pixel ranges, receives it from every
/// rank and merges them in rank order. Both move about 8 bytes a pixel (colour and depth) for
/// the swap and 4 for the gather.
/// 
/// Sort-first: each rank's tile (its columns of the frame) is sent to rank 0, which places them
/// (tile_composite).
#pragma once

#include <cstdint>
#include <vector>

#include "pace/composite/composite.hpp"
#include "pace/distributed/mpi_exchange.hpp"

namespace pace {

/// A contiguous range of a frame's pixels that one rank composites.
struct pixel_range {
    /// pixels, from the frame's first @{
    std::size_t first = 0, count = 0;
    /// @}
    /// Same range.
    bool operator==(const pixel_range&) const = default;
};
/// The range of a frame's `pixels` a rank holds at the end of binary swap among `size` ranks (a
/// power of two), and the range it owns in direct send.
pixel_range binary_swap_range(std::size_t pixels, int size, int rank);
/// The range rank `rank` owns and composites in direct send among `size` ranks.
pixel_range direct_send_range(std::size_t pixels, int size, int rank);
/// Whether n is a power of two (binary swap needs one).
bool is_power_of_two(int n);

/// Composites a frame across MPI ranks: binary swap, direct send or tiles gathered.
class mpi_compositor {
public:
    /// A compositor of rank `rank` among `size`, its messages through `exchange`.
    mpi_compositor(mpi_exchange& exchange, int rank, int size) : exchange_(exchange), rank_(rank), size_(size) {}

    /// Every rank's layer (the whole frame, its share drawn; equal sizes on every rank)
    /// composited; on rank 0 `out` gets the frame's colour. The layer is overwritten (it is the
    /// swap's working image). `frame` tells the messages of one frame from the next.
    status composite_depth(depth_frame& layer, image_rgba8& out, std::uint64_t frame);
    /// Every rank's tile; on rank 0 `out` gets the width x height frame they cover.
    status composite_tiles(const image_tile& tile, std::uint32_t width, std::uint32_t height, image_rgba8& out,
                           std::uint64_t frame);

    /// The last composite's bytes sent and received by this rank.
    std::uint64_t bytes_sent() const { return sent_; }
    /// The last composite's bytes received by this rank.
    std::uint64_t bytes_received() const { return received_; }

private:
    status binary_swap(depth_frame& layer, std::uint64_t frame);
    status direct_send(depth_frame& layer, std::uint64_t frame);
    status gather_colour(const depth_frame& layer, image_rgba8& out, std::uint64_t frame);

    mpi_exchange& exchange_;
    int rank_, size_;
    std::uint64_t sent_ = 0, received_ = 0;
    /// Kept from frame to frame (fresh frame-sized arrays fault in every page again).
    std::vector<std::uint8_t> colour_in_;
    std::vector<float> depth_in_;
    std::vector<image_tile> tiles_;
};

}  // namespace pace
