#include "pace/composite/multi_device.hpp"

#include <string>

#include "pace/device/render_thread.hpp"

namespace pace {

std::string_view to_string(frame_split split) { return split == frame_split::sort_first ? "sort-first" : "sort-last"; }

namespace {

std::string device_name(std::uint32_t index) { return "multi_device: device " + std::to_string(index); }

}  // namespace

result<std::unique_ptr<multi_device>> multi_device::create(std::uint32_t count, frame_split split, std::uint32_t width,
                                                           std::uint32_t height, const backend_factory& make_backend,
                                                           const part_factory& make_part) {
    if (count == 0 || count > 16)
        return make_error(log_code::invalid_argument, "multi_device: " + std::to_string(count) + " devices (1 to 16)");
    if (split == frame_split::sort_first && count > width)
        return make_error(log_code::invalid_argument, "multi_device: " + std::to_string(count) + " tiles in a frame " +
                                                          std::to_string(width) + " wide");
    std::unique_ptr<multi_device> m(new multi_device());
    m->split_ = split;
    m->width_ = width, m->height_ = height;
    const std::vector<tile_rect> tiles = split_into_tiles(width, height, count);
    for (std::uint32_t k = 0; k < count; ++k) {
        auto b = render_thread_backend::create([&make_backend, k] { return make_backend(k); });
        if (!b) return make_error(b.err().code, device_name(k) + ": " + b.err().message);
        const extent2d size = (*b)->default_target_size();
        if (size != extent2d{width, height})
            return make_error(log_code::invalid_argument, device_name(k) + ": its default target is " +
                                                              std::to_string(size.width) + "x" + std::to_string(size.height) +
                                                              ", the frame " + std::to_string(width) + "x" + std::to_string(height));
        const device_share share{.index = k, .count = count, .split = split,
                                 .tile = split == frame_split::sort_first ? tiles[k] : tile_rect{0, 0, width, height}};
        auto part = make_part(**b, share);
        if (!part) return make_error(part.err().code, device_name(k) + ": " + part.err().message);
        auto reader = std::make_unique<depth_reader>(**b);
        m->devices_.push_back({std::move(*b), std::move(*part), share, std::move(reader), {}});
    }
    m->timings_.device_ms.assign(count, 0.0);
    return m;
}

multi_device::~multi_device() {
    for (device& d : devices_) d.part.reset(), d.reader.reset();  // each scene and reader before its backend
}

status multi_device::render(std::uint64_t frame) {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    // Every device's frame handed over first: each render thread executes while the next is built.
    for (device& d : devices_) {
        d.part->set_frame(frame);
        if (status s = d.part->renderer().render(); !s) return make_error(s.err().code, device_name(d.share.index) + ": " + s.err().message);
    }
    layers_.resize(split_ == frame_split::sort_last ? devices_.size() : 0);
    tiles_.resize(split_ == frame_split::sort_first ? devices_.size() : 0);
    timings_.bytes = 0;
    for (device& d : devices_) {
        const std::string name = device_name(d.share.index);
        if (split_ == frame_split::sort_last) {
            depth_frame& f = layers_[d.share.index];
            if (status s = d.reader->read(f); !s) return make_error(s.err().code, name + ": " + s.err().message);
            timings_.bytes += f.colour.size() + f.depth.size() * sizeof(float);
        } else {
            if (status s = d.b->read_pixels_into({}, d.colour); !s) return make_error(s.err().code, name + ": " + s.err().message);
            image_tile& t = tiles_[d.share.index];
            crop_tile(d.colour, d.share.tile, t);
            timings_.bytes += t.image.pixels.size();
        }
        timings_.device_ms[d.share.index] = std::chrono::duration<double, std::milli>(clock::now() - start).count();
    }
    const auto composite_start = clock::now();
    if (split_ == frame_split::sort_last) {
        if (status s = depth_composite(layers_, out_); !s) return s;
    } else {
        if (status s = tile_composite(tiles_, width_, height_, tiled_); !s) return s;
        out_.width = width_, out_.height = height_;
        std::swap(out_.colour, tiled_.pixels);  // the two arrays trade places each frame: both kept
        out_.depth.clear();
    }
    timings_.composite_ms = std::chrono::duration<double, std::milli>(clock::now() - composite_start).count();
    return {};
}

}  // namespace pace
