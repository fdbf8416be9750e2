#include "pace/distributed/mpi_compositor.hpp"

#include <algorithm>
#include <cstring>
#include <string>

namespace pace {

namespace {

// Message kinds within a frame (frame_tag): two a binary-swap round (colour, depth), then
// direct send, the gather and the tiles.
constexpr int swap_kind(int round, int part) { return 1 + round * 2 + part; }  // rounds 0..3 (16 ranks)
constexpr int direct_colour = 9, direct_depth = 10, gather_kind = 11, tile_kind = 12;

// A span's elements into another of the same length (none: nothing touched).
template <class T>
void copy_into(std::span<T> to, std::span<const T> from) {
    if (!from.empty()) std::memcpy(to.data(), from.data(), from.size_bytes());
}

std::string frame_step(std::uint64_t frame, const char* step) { return "frame " + std::to_string(frame) + " " + step; }

}  // namespace

bool is_power_of_two(int n) { return n > 0 && (n & (n - 1)) == 0; }

pixel_range binary_swap_range(std::size_t pixels, int size, int rank) {
    pixel_range r{0, pixels};
    for (int bit = 1; bit < size; bit <<= 1) {
        const std::size_t half = r.count / 2;
        if (rank & bit) {
            r.first += half;
            r.count -= half;
        } else {
            r.count = half;
        }
    }
    return r;
}

pixel_range direct_send_range(std::size_t pixels, int size, int rank) {
    const std::size_t first = pixels * std::size_t(rank) / std::size_t(size);
    return {first, pixels * std::size_t(rank + 1) / std::size_t(size) - first};
}

status mpi_compositor::binary_swap(depth_frame& layer, std::uint64_t frame) {
    const std::size_t pixels = std::size_t(layer.width) * layer.height;
    pixel_range held{0, pixels};
    int round = 0;
    for (int bit = 1; bit < size_; bit <<= 1, ++round) {
        const int partner = rank_ ^ bit;
        const std::size_t half = held.count / 2;
        // The lower rank keeps the lower half; each sends the half it gives up.
        const pixel_range lower{held.first, half}, upper{held.first + half, held.count - half};
        const pixel_range keep = rank_ & bit ? upper : lower, give = rank_ & bit ? lower : upper;
        colour_in_.resize(keep.count * 4);
        depth_in_.resize(keep.count);
        const int tag_c = frame_tag(frame, swap_kind(round, 0)), tag_d = frame_tag(frame, swap_kind(round, 1));
        std::span<std::uint8_t> colour(layer.colour);
        std::span<float> depth(layer.depth);
        if (status s = exchange_.receive(std::span(colour_in_), partner, tag_c); !s) return s;
        if (status s = exchange_.receive(std::span(depth_in_), partner, tag_d); !s) return s;
        if (status s = exchange_.send(std::span<const std::uint8_t>(colour.subspan(give.first * 4, give.count * 4)), partner, tag_c); !s)
            return s;
        if (status s = exchange_.send(std::span<const float>(depth.subspan(give.first, give.count)), partner, tag_d); !s)
            return s;
        if (status s = exchange_.wait(frame_step(frame, ("sort-last binary swap, round " + std::to_string(round + 1)).c_str()));
            !s)
            return s;
        depth_merge(colour.subspan(keep.first * 4, keep.count * 4), depth.subspan(keep.first, keep.count), colour_in_,
                    depth_in_, partner < rank_);
        held = keep;
    }
    return {};
}

status mpi_compositor::direct_send(depth_frame& layer, std::uint64_t frame) {
    const std::size_t pixels = std::size_t(layer.width) * layer.height;
    const pixel_range mine = direct_send_range(pixels, size_, rank_);
    // Slot p holds rank p's pixels of my range (my own copied into slot rank_).
    colour_in_.resize(mine.count * 4 * std::size_t(size_));
    depth_in_.resize(mine.count * std::size_t(size_));
    std::span<std::uint8_t> colour(layer.colour), colour_in(colour_in_);
    std::span<float> depth(layer.depth), depth_in(depth_in_);
    const int tag_c = frame_tag(frame, direct_colour), tag_d = frame_tag(frame, direct_depth);
    for (int p = 0; p < size_; ++p) {
        if (p == rank_) continue;
        const pixel_range theirs = direct_send_range(pixels, size_, p);
        if (status s = exchange_.receive(colour_in.subspan(mine.count * 4 * std::size_t(p), mine.count * 4), p, tag_c); !s) return s;
        if (status s = exchange_.receive(depth_in.subspan(mine.count * std::size_t(p), mine.count), p, tag_d); !s) return s;
        if (status s = exchange_.send(std::span<const std::uint8_t>(colour.subspan(theirs.first * 4, theirs.count * 4)), p, tag_c); !s)
            return s;
        if (status s = exchange_.send(std::span<const float>(depth.subspan(theirs.first, theirs.count)), p, tag_d); !s) return s;
    }
    copy_into(colour_in.subspan(mine.count * 4 * std::size_t(rank_), mine.count * 4),
              std::span<const std::uint8_t>(colour.subspan(mine.first * 4, mine.count * 4)));
    copy_into(depth_in.subspan(mine.count * std::size_t(rank_), mine.count),
              std::span<const float>(depth.subspan(mine.first, mine.count)));
    if (status s = exchange_.wait(frame_step(frame, "sort-last direct send")); !s) return s;
    // In rank order: rank 0's pixels first, each later rank's only where strictly nearer.
    std::span<std::uint8_t> out_colour = colour.subspan(mine.first * 4, mine.count * 4);
    std::span<float> out_depth = depth.subspan(mine.first, mine.count);
    copy_into(out_colour, std::span<const std::uint8_t>(colour_in.first(mine.count * 4)));
    copy_into(out_depth, std::span<const float>(depth_in.first(mine.count)));
    for (int p = 1; p < size_; ++p)
        depth_merge(out_colour, out_depth, colour_in.subspan(mine.count * 4 * std::size_t(p), mine.count * 4),
                    depth_in.subspan(mine.count * std::size_t(p), mine.count), false);
    return {};
}

status mpi_compositor::gather_colour(const depth_frame& layer, image_rgba8& out, std::uint64_t frame) {
    const std::size_t pixels = std::size_t(layer.width) * layer.height;
    auto range_of = [&](int r) {
        return is_power_of_two(size_) ? binary_swap_range(pixels, size_, r) : direct_send_range(pixels, size_, r);
    };
    const int tag = frame_tag(frame, gather_kind);
    if (rank_ != 0) {
        const pixel_range mine = range_of(rank_);
        if (status s = exchange_.send(layer.colour.data() + mine.first * 4, mine.count * 4, 0, tag); !s) return s;
        return exchange_.wait(frame_step(frame, "sort-last gather to rank 0"));
    }
    out.width = layer.width, out.height = layer.height;
    out.pixels.resize(pixels * 4);
    for (int p = 1; p < size_; ++p) {
        const pixel_range theirs = range_of(p);
        if (status s = exchange_.receive(out.pixels.data() + theirs.first * 4, theirs.count * 4, p, tag); !s) return s;
    }
    const pixel_range mine = range_of(0);
    copy_into(std::span(out.pixels).subspan(mine.first * 4, mine.count * 4),
              std::span<const std::uint8_t>(layer.colour).subspan(mine.first * 4, mine.count * 4));
    return exchange_.wait(frame_step(frame, "sort-last gather to rank 0"));
}

status mpi_compositor::composite_depth(depth_frame& layer, image_rgba8& out, std::uint64_t frame) {
    const std::size_t pixels = std::size_t(layer.width) * layer.height;
    if (layer.colour.size() != pixels * 4 || layer.depth.size() != pixels)
        return make_error(log_code::invalid_argument, "mpi_compositor: rank " + std::to_string(rank_) + "'s layer holds " +
                                                          std::to_string(layer.colour.size()) + " colour bytes and " +
                                                          std::to_string(layer.depth.size()) + " depths for " +
                                                          std::to_string(layer.width) + "x" + std::to_string(layer.height));
    if (size_ > 16)
        return make_error(log_code::invalid_argument, "mpi_compositor: " + std::to_string(size_) + " ranks (at most 16)");
    const std::uint64_t sent = exchange_.bytes_sent(), received = exchange_.bytes_received();
    status s = is_power_of_two(size_) ? binary_swap(layer, frame) : direct_send(layer, frame);
    if (s) s = gather_colour(layer, out, frame);
    sent_ = exchange_.bytes_sent() - sent, received_ = exchange_.bytes_received() - received;
    return s;
}

status mpi_compositor::composite_tiles(const image_tile& tile, std::uint32_t width, std::uint32_t height,
                                       image_rgba8& out, std::uint64_t frame) {
    const std::vector<tile_rect> rects = split_into_tiles(width, height, std::uint32_t(size_));
    if (rects.size() != std::size_t(size_))
        return make_error(log_code::invalid_argument, "mpi_compositor: " + std::to_string(size_) + " tiles in a frame " +
                                                          std::to_string(width) + " wide");
    const tile_rect& r = rects[std::size_t(rank_)];
    if (tile.x != r.x || tile.y != r.y || tile.image.width != r.width || tile.image.height != r.height ||
        tile.image.pixels.size() != std::size_t(r.width) * r.height * 4)
        return make_error(log_code::invalid_argument, "mpi_compositor: rank " + std::to_string(rank_) + "'s tile is not its " +
                                                          std::to_string(r.width) + "x" + std::to_string(r.height) +
                                                          " columns at " + std::to_string(r.x));
    const std::uint64_t sent = exchange_.bytes_sent(), received = exchange_.bytes_received();
    const int tag = frame_tag(frame, tile_kind);
    status s;
    if (rank_ != 0) {
        s = exchange_.send(tile.image.pixels.data(), tile.image.pixels.size(), 0, tag);
        if (s) s = exchange_.wait(frame_step(frame, "sort-first gather to rank 0"));
    } else {
        tiles_.resize(std::size_t(size_));
        for (int p = 1; p < size_ && s; ++p) {
            const tile_rect& q = rects[std::size_t(p)];
            image_tile& t = tiles_[std::size_t(p)];
            t.x = q.x, t.y = q.y, t.image.width = q.width, t.image.height = q.height;
            t.image.pixels.resize(std::size_t(q.width) * q.height * 4);
            s = exchange_.receive(t.image.pixels.data(), t.image.pixels.size(), p, tag);
        }
        tiles_[0] = tile;
        if (s) s = exchange_.wait(frame_step(frame, "sort-first gather to rank 0"));
        if (s) s = tile_composite(tiles_, width, height, out);
    }
    sent_ = exchange_.bytes_sent() - sent, received_ = exchange_.bytes_received() - received;
    return s;
}

}  // namespace pace
