/// \file
/// Compositing (sort-last and sort-first rendering, thesis 3.3.4 and 3.3.6): renderings of one
/// frame made apart — on several devices, in several processes — put together into one.
/// 
/// Sort-last: each device draws its share of the instances over the whole frame; a layer is its
/// colour and depth. depth_composite keeps, per pixel, the layer whose depth is nearest, and on
/// equal depths the one of the lowest index: the result depends on the layers' indices, never on
/// the order they arrive in, and pixels no layer drew keep the first layer's (its clear colour at
/// depth 1). The merge of two layers is the same rule on any span of pixels, so partial images
/// (binary swap's halves) composite alike when each holds a contiguous range of indices.
/// 
/// Sort-first: each device draws a tile of the frame; tile_composite places the tiles, which
/// must cover the frame once.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "pace/device/backend.hpp"
#include "pace/base/image.hpp"
#include "pace/base/result.hpp"

namespace pace {

/// A frame's colour (RGBA8) and depth (one float a pixel), row 0 first, as read_pixels and
/// copy_depth give them.
struct depth_frame {
    /// pixels @{
    std::uint32_t width = 0, height = 0;
    /// @}
    std::vector<std::uint8_t> colour{};  ///< width * height * 4
    std::vector<float> depth{};          ///< width * height
    /// The colour as an image.
    image_rgba8 image() const { return {width, height, colour}; }
};

/// The colour and depth a target holds now (render_target_handle{}: the default target; depth32f,
/// one sample), after what was executed: a layer to composite. Executes a stream of its own (a
/// copy_depth into a buffer it makes) and waits for the device.
result<depth_frame> read_depth_frame(backend& b, render_target_handle target = {});
/// The same into `into`, whose arrays are reused (fresh pages cost: a frame-sized allocation
/// faults in every page again).
status read_depth_frame(backend& b, depth_frame& into, render_target_handle target = {});

/// Layers read from one backend frame after frame, into the caller's arrays, through a depth
/// buffer it keeps (made again only when the frame grows): a fresh one per read is another
/// frame-sized allocation for the device. Destroy it before its backend.
class depth_reader {
public:
    /// A reader of `b`'s frames.
    explicit depth_reader(backend& b) : b_(&b) {}
    ~depth_reader();
    depth_reader(const depth_reader&) = delete;
    depth_reader& operator=(const depth_reader&) = delete;
    /// Reads the target's colour and depth into `into`, reusing its arrays.
    status read(depth_frame& into, render_target_handle target = {});

private:
    backend* b_;
    buffer_handle buffer_{};
    std::uint64_t size_ = 0;
};

/// Onto (colour, depth), pixel by pixel, `over`'s pixel where its depth is nearer, or equal and
/// over_wins_ties (over holds lower indices). The spans hold the same pixels (colour four bytes a
/// pixel); the caller checks the lengths.
void depth_merge(std::span<std::uint8_t> colour, std::span<float> depth, std::span<const std::uint8_t> over_colour,
                 std::span<const float> over_depth, bool over_wins_ties);

/// The layers composited, layer 0 first; an error naming the layer that is not the first's size
/// or whose arrays do not match it.
result<depth_frame> depth_composite(std::span<const depth_frame> layers);
/// The same into `out`, reusing its arrays frame after frame.
status depth_composite(std::span<const depth_frame> layers, depth_frame& out);

/// A rectangle of a frame and its pixels, as a sort-first device draws it.
struct image_tile {
    /// where its row 0, column 0 goes in the frame @{
    std::uint32_t x = 0, y = 0;
    /// @}
    image_rgba8 image{};  ///< its pixels
};
/// The tiles placed into a width x height frame; an error naming the tile that reaches out of the
/// frame or over another, or the first pixel no tile covers.
result<image_rgba8> tile_composite(std::span<const image_tile> tiles, std::uint32_t width, std::uint32_t height);
/// The same into `out`, reusing its pixels frame after frame.
status tile_composite(std::span<const image_tile> tiles, std::uint32_t width, std::uint32_t height, image_rgba8& out);

/// The frame cut into n tiles for sort-first rendering: n columns (stripes the full height), as
/// even as whole pixels allow, left to right.
struct tile_rect {
    /// pixels @{
    std::uint32_t x = 0, y = 0, width = 0, height = 0;
    /// @}
};
/// The tiles of a width x height frame split into n columns.
std::vector<tile_rect> split_into_tiles(std::uint32_t width, std::uint32_t height, std::uint32_t n);

/// The tile `r` of a whole frame's colour into `into`, its pixels reused (a sort-first device
/// draws the whole target, scissored; the tile is what it hands on). `r` lies inside the frame.
void crop_tile(const image_rgba8& frame, const tile_rect& r, image_tile& into);

}  // namespace pace
