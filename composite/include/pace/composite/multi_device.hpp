/// \file
/// Several devices rendering one frame in one process (thesis 3.3.4: "split the viewport into
/// sections rendered in parallel on multiple contexts"), composited into one (composite.hpp).
/// 
/// Each device is a backend of its own on a render thread of its own (render_thread_backend), with
/// the application's part of the scene on it: a part, made once per device by the application's
/// factory, that owns that device's scene and renderer. Sort-last: each part draws its share of
/// the instances over the whole frame, and the layers are depth-composited (the lowest device on
/// a tie). Sort-first: each part draws its tile of the frame (default_pass::scissor, culled
/// against the tile), and the tiles are put together. render() hands every device its frame
/// before it reads any back, so the devices draw side by side.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string_view>
#include <vector>

#include "pace/device/backend.hpp"
#include "pace/composite/composite.hpp"
#include "pace/frame/renderer.hpp"

namespace pace {

/// How several devices share a frame: each draws a slice of the scene (sort-last, composited by
/// depth) or a tile of the frame (sort-first).
enum class frame_split : std::uint8_t { sort_last, sort_first };
/// The split's name, as --split takes it.
std::string_view to_string(frame_split split);

/// What one device draws: its index among count, and for sort-first its tile.
struct device_share {
    /// which device of how many @{
    std::uint32_t index = 0, count = 1;
    /// @}
    frame_split split = frame_split::sort_last;  ///< how the frame is shared
    tile_rect tile{};  ///< sort-first: the columns it draws (split_into_tiles); sort-last: the frame
};

/// The application's scene on one device.
class device_part {
public:
    virtual ~device_part() = default;
    /// The part's renderer, which draws its share.
    virtual pace::renderer& renderer() = 0;
    virtual void set_frame(std::uint64_t frame) = 0;  ///< before each render
};

/// Several devices in one process, each drawing its share of the frame on its own render thread.
class multi_device {
public:
    /// Makes device `index`'s backend.
    using backend_factory = std::function<result<std::unique_ptr<backend>>(std::uint32_t index)>;
    /// Makes the application's scene on one device, for its share.
    using part_factory = std::function<result<std::unique_ptr<device_part>>(backend& b, const device_share& share)>;

    /// `count` devices (1 to 16) of width x height each; the first error of a device or its part,
    /// naming the device.
    static result<std::unique_ptr<multi_device>> create(std::uint32_t count, frame_split split, std::uint32_t width,
                                                        std::uint32_t height, const backend_factory& make_backend,
                                                        const part_factory& make_part);
    ~multi_device();

    /// Renders `frame` on every device and composites it (frame()); the first error names the device.
    status render(std::uint64_t frame);
    /// The latest composited frame (sort-first: colour only), valid until the next render. Its
    /// arrays and the layers' are kept from frame to frame: a fresh frame-sized allocation
    /// faults in every page again, which costs more than the compositing (docs/findings.md,
    /// "Several devices").
    const depth_frame& frame() const { return out_; }

    /// Where a frame's time went: each device's time to its pixels and the compositing.
    struct timings {
        std::vector<double> device_ms{};  ///< each device: from handing its frame over to its pixels read back
        double composite_ms = 0.0;  ///< milliseconds to composite the layers
        std::uint64_t bytes = 0;  ///< read back from the devices for the frame
    };
    /// Where the latest frame's time went.
    const timings& last_timings() const { return timings_; }
    /// Devices.
    std::uint32_t count() const { return std::uint32_t(devices_.size()); }
    /// How the frame is shared.
    frame_split split() const { return split_; }
    /// Device `index`'s backend.
    backend& device_backend(std::uint32_t index) { return *devices_[index].b; }
    /// Device `index`'s part of the scene.
    device_part& part(std::uint32_t index) { return *devices_[index].part; }

private:
    struct device {
        std::unique_ptr<backend> b{};
        std::unique_ptr<device_part> part{};
        device_share share{};
        std::unique_ptr<depth_reader> reader{};  ///< sort-last: its layers, read through one kept buffer
        image_rgba8 colour{};                    ///< sort-first: its frame, read into the same pixels
    };
    multi_device() = default;

    std::vector<device> devices_;
    frame_split split_ = frame_split::sort_last;
    std::uint32_t width_ = 0, height_ = 0;
    timings timings_;
    std::vector<depth_frame> layers_;
    std::vector<image_tile> tiles_;
    image_rgba8 tiled_;
    depth_frame out_;
};

}  // namespace pace
