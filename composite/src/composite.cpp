#include "pace/composite/composite.hpp"

#include <algorithm>
#include <cstring>
#include <string>

#include "pace/base/parallel.hpp"

namespace pace {

result<depth_frame> read_depth_frame(backend& b, render_target_handle target) {
    depth_frame f;
    if (status s = read_depth_frame(b, f, target); !s) return s.err();
    return f;
}

status read_depth_frame(backend& b, depth_frame& into, render_target_handle target) {
    return depth_reader(b).read(into, target);
}

depth_reader::~depth_reader() {
    if (buffer_.valid()) (void)b_->destroy(buffer_);
}

status depth_reader::read(depth_frame& into, render_target_handle target) {
    image_rgba8 colour{0, 0, std::move(into.colour)};  // its pixels reused
    status read = b_->read_pixels_into(target, colour);
    into.colour = std::move(colour.pixels);
    if (!read) return read;
    const std::size_t pixels = std::size_t(colour.width) * colour.height;
    const std::uint64_t bytes = pixels * sizeof(float);
    if (!buffer_.valid() || size_ < bytes) {
        if (buffer_.valid()) (void)b_->destroy(buffer_);
        buffer_ = {};
        auto made = b_->create_buffer({.name = "pace.read_depth", .kind = buffer_kind::storage, .usage = buffer_usage::static_,
                                       .size = bytes});
        if (!made) return made.err();
        buffer_ = *made;
        size_ = bytes;
    }
    command_stream s;
    s.copy_depth({.target = target, .buffer = buffer_, .offset = 0});
    s.barrier({.before = access::transfer, .after = access::host_read});
    if (status done = b_->execute(s); !done) return done;
    into.width = colour.width, into.height = colour.height;
    into.depth.resize(pixels);
    return b_->read_buffer_into(buffer_, 0, std::as_writable_bytes(std::span(into.depth)));
}

void depth_merge(std::span<std::uint8_t> colour, std::span<float> depth, std::span<const std::uint8_t> over_colour,
                 std::span<const float> over_depth, bool over_wins_ties) {
    const std::size_t n = depth.size();
    // Branch-free and vectorised: a mask per pixel selects the colour's and the depth's bits
    // (the rule: least (depth, index) wins). With a branch or a select GCC kept the loop scalar,
    // 5.3 ns a pixel where the depths are not coherent; as masks it is memory-bound (0.5 ns).
    std::uint32_t* __restrict c = reinterpret_cast<std::uint32_t*>(colour.data());
    const std::uint32_t* __restrict oc = reinterpret_cast<const std::uint32_t*>(over_colour.data());
    float* __restrict d = depth.data();
    const float* __restrict od = over_depth.data();
    if (over_wins_ties) {
        for (std::size_t i = 0; i < n; ++i) {
            const bool take = od[i] <= d[i];
            const std::uint32_t m = 0u - std::uint32_t(take);
            c[i] = (oc[i] & m) | (c[i] & ~m);
            d[i] = take ? od[i] : d[i];
        }
    } else {
        for (std::size_t i = 0; i < n; ++i) {
            const bool take = od[i] < d[i];
            const std::uint32_t m = 0u - std::uint32_t(take);
            c[i] = (oc[i] & m) | (c[i] & ~m);
            d[i] = take ? od[i] : d[i];
        }
    }
}

namespace {

status check_layer(const depth_frame& f, std::size_t index, std::uint32_t width, std::uint32_t height) {
    const std::string which = "depth_composite: layer " + std::to_string(index);
    if (f.width != width || f.height != height)
        return make_error(log_code::invalid_argument, which + " is " + std::to_string(f.width) + "x" + std::to_string(f.height) +
                                                          ", layer 0 " + std::to_string(width) + "x" + std::to_string(height));
    const std::size_t pixels = std::size_t(width) * height;
    if (f.colour.size() != pixels * 4 || f.depth.size() != pixels)
        return make_error(log_code::invalid_argument, which + ": " + std::to_string(f.colour.size()) + " colour bytes and " +
                                                          std::to_string(f.depth.size()) + " depths for " +
                                                          std::to_string(pixels) + " pixels");
    return {};
}

}  // namespace

result<depth_frame> depth_composite(std::span<const depth_frame> layers) {
    depth_frame out;
    if (status s = depth_composite(layers, out); !s) return s.err();
    return out;
}

status depth_composite(std::span<const depth_frame> layers, depth_frame& out) {
    if (layers.empty()) return make_error(log_code::invalid_argument, "depth_composite: no layers");
    const std::uint32_t w = layers[0].width, h = layers[0].height;
    for (std::size_t k = 0; k < layers.size(); ++k)
        if (status s = check_layer(layers[k], k, w, h); !s) return s;
    out.width = w, out.height = h;
    out.colour.resize(layers[0].colour.size());
    out.depth.resize(layers[0].depth.size());
    // Rows side by side; each row takes layer 0, then the others in index order, so ties go to
    // the lowest.
    parallel_for(std::size_t(0), std::size_t(h), [&](std::size_t y) {
        const std::size_t at = y * w;
        std::memcpy(out.colour.data() + at * 4, layers[0].colour.data() + at * 4, std::size_t(w) * 4);
        std::memcpy(out.depth.data() + at, layers[0].depth.data() + at, std::size_t(w) * sizeof(float));
        for (std::size_t k = 1; k < layers.size(); ++k)
            depth_merge(std::span(out.colour).subspan(at * 4, std::size_t(w) * 4), std::span(out.depth).subspan(at, w),
                        std::span(layers[k].colour).subspan(at * 4, std::size_t(w) * 4),
                        std::span(layers[k].depth).subspan(at, w), false);
    });
    return {};
}

result<image_rgba8> tile_composite(std::span<const image_tile> tiles, std::uint32_t width, std::uint32_t height) {
    image_rgba8 out;
    if (status s = tile_composite(tiles, width, height, out); !s) return s.err();
    return out;
}

status tile_composite(std::span<const image_tile> tiles, std::uint32_t width, std::uint32_t height, image_rgba8& out) {
    // The rectangles checked first (inside the frame, apart, covering it), then the rows copied.
    auto inside = [](const image_tile& t, std::uint32_t x, std::uint32_t y) {
        return x >= t.x && x < t.x + t.image.width && y >= t.y && y < t.y + t.image.height;
    };
    std::uint64_t area = 0;
    for (std::size_t k = 0; k < tiles.size(); ++k) {
        const image_tile& t = tiles[k];
        const std::string which = "tile_composite: tile " + std::to_string(k);
        if (t.image.pixels.size() != std::size_t(t.image.width) * t.image.height * 4)
            return make_error(log_code::invalid_argument, which + ": its pixels do not match its size");
        if (std::uint64_t(t.x) + t.image.width > width || std::uint64_t(t.y) + t.image.height > height)
            return make_error(log_code::out_of_range, which + " (" + std::to_string(t.image.width) + "x" +
                                                          std::to_string(t.image.height) + " at " + std::to_string(t.x) +
                                                          "," + std::to_string(t.y) + ") reaches out of the " +
                                                          std::to_string(width) + "x" + std::to_string(height) + " frame");
        for (std::size_t j = 0; j < k; ++j) {
            const image_tile& o = tiles[j];
            const std::uint32_t x0 = std::max(t.x, o.x), y0 = std::max(t.y, o.y);
            if (x0 < std::min(t.x + t.image.width, o.x + o.image.width) && y0 < std::min(t.y + t.image.height, o.y + o.image.height))
                return make_error(log_code::invalid_argument, which + " overlaps tile " + std::to_string(j) + " at pixel " +
                                                                  std::to_string(x0) + "," + std::to_string(y0));
        }
        area += std::uint64_t(t.image.width) * t.image.height;
    }
    if (area != std::uint64_t(width) * height)  // apart, so some pixel is left: name the first
        for (std::uint32_t y = 0; y < height; ++y)
            for (std::uint32_t x = 0; x < width; ++x)
                if (std::none_of(tiles.begin(), tiles.end(), [&](const image_tile& t) { return inside(t, x, y); }))
                    return make_error(log_code::invalid_argument, "tile_composite: no tile covers pixel " + std::to_string(x) +
                                                                      "," + std::to_string(y));
    out.width = width, out.height = height;
    out.pixels.resize(std::size_t(width) * height * 4);
    for (const image_tile& t : tiles)
        parallel_for(std::size_t(0), std::size_t(t.image.height), [&](std::size_t y) {
            std::memcpy(out.pixels.data() + ((t.y + y) * std::size_t(width) + t.x) * 4,
                        t.image.pixels.data() + y * t.image.width * 4, std::size_t(t.image.width) * 4);
        });
    return {};
}

void crop_tile(const image_rgba8& frame, const tile_rect& r, image_tile& into) {
    into.x = r.x, into.y = r.y;
    into.image.width = r.width, into.image.height = r.height;
    into.image.pixels.resize(std::size_t(r.width) * r.height * 4);
    const std::size_t row = std::size_t(r.width) * 4;
    for (std::uint32_t y = 0; y < r.height; ++y)
        std::memcpy(into.image.pixels.data() + std::size_t(y) * row,
                    frame.pixels.data() + (std::size_t(r.y + y) * frame.width + r.x) * 4, row);
}

std::vector<tile_rect> split_into_tiles(std::uint32_t width, std::uint32_t height, std::uint32_t n) {
    std::vector<tile_rect> tiles;
    if (n == 0) return tiles;
    for (std::uint32_t k = 0; k < n; ++k) {
        const std::uint32_t x0 = std::uint32_t(std::uint64_t(width) * k / n), x1 = std::uint32_t(std::uint64_t(width) * (k + 1) / n);
        tiles.push_back({x0, 0, x1 - x0, height});
    }
    return tiles;
}

}  // namespace pace
