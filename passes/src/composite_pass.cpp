#include "pace/passes/composite_pass.hpp"

#include <array>
#include <cstring>

namespace pace {

result<std::unique_ptr<composite_pass>> composite_pass::create(backend& b, mode m, std::uint32_t count, std::uint32_t width,
                                                               std::uint32_t height, std::string name) {
    if (count == 0 || count > 64)
        return make_error(log_code::invalid_argument, "composite pass '" + name + "': " + std::to_string(count) +
                                                          " layers (1 to 64)");
    if (width == 0 || height == 0 || width > 16384 || height > 16384)
        return make_error(log_code::invalid_argument, "composite pass '" + name + "': a frame of " + std::to_string(width) +
                                                          "x" + std::to_string(height) + " (1 to 16384 a side)");
    std::unique_ptr<composite_pass> p(new composite_pass(b, name, m));
    p->width_ = width, p->height_ = height;
    p->rects_ = m == mode::tiles ? split_into_tiles(width, height, count)
                                 : std::vector<tile_rect>(count, tile_rect{0, 0, width, height});
    for (std::uint32_t k = 0; k < count; ++k) {
        const tile_rect& r = p->rects_[k];
        if (r.width == 0)
            return make_error(log_code::invalid_argument, "composite pass '" + name + "': " + std::to_string(count) +
                                                              " tiles in a frame " + std::to_string(width) + " wide");
        const std::string which = name + "." + std::to_string(k);
        auto color = b.create_texture({.name = which + ".color", .width = r.width, .height = r.height, .format = texture_format::rgba8});
        if (!color) return color.err();
        texture_handle depth = *color;  // a tile reads no depth: its colour stands in the slot
        if (m == mode::depth) {
            auto d = b.create_texture({.name = which + ".depth", .width = r.width, .height = r.height, .format = texture_format::r32f});
            if (!d) {
                (void)b.destroy(*color);
                return d.err();
            }
            depth = *d;
        }
        const sampler_desc nearest{.filter = texture_filter::nearest, .repeat = false};
        parameter_block_desc params{.name = which + ".layer", .textures = {{*color, nearest}, {depth, nearest}}};
        params.set_constants(glm::vec4(m == mode::depth ? 1.0f : 0.0f, 0, 0, 0));
        auto drawable = pass_drawable::create(
            b, {.pipeline = {.name = which + ".pipeline",
                             .program = "composite",
                             .format = vertex_format::interleaved({{vertex_semantic::position, vertex_type::float3}}),
                             .instance_inputs = instance_input::transform,
                             .cull = cull_mode::none,
                             .depth_test = m == mode::depth,
                             .depth_write = m == mode::depth},
                .vertices = {.name = which + ".triangle", .kind = buffer_kind::vertex, .usage = buffer_usage::static_write_only,
                             .initial_data = std::as_bytes(std::span(fullscreen_corners))},
                .indices = {.name = which + ".indices", .kind = buffer_kind::index, .usage = buffer_usage::static_write_only,
                            .initial_data = std::as_bytes(std::span(fullscreen_indices))},
                .parameters = params});
        if (!drawable) {
            (void)b.destroy(*color);
            if (depth != *color) (void)b.destroy(depth);
            return drawable.err();
        }
        p->layers_.push_back({*color, depth, std::move(*drawable), {}, {}, false});
    }
    return p;
}

composite_pass::~composite_pass() {
    for (layer& l : layers_) {
        if (l.depth != l.color) (void)backend_.destroy(l.depth);
        (void)backend_.destroy(l.color);
    }
}

status composite_pass::set_layer(std::uint32_t index, const depth_frame& f) {
    const std::string which = "composite pass '" + name() + "': layer " + std::to_string(index);
    if (mode_ != mode::depth) return make_error(log_code::invalid_argument, which + ": the pass composites tiles");
    if (index >= layers_.size())
        return make_error(log_code::out_of_range, which + ": the pass has " + std::to_string(layers_.size()) + " layers");
    const std::size_t pixels = std::size_t(width_) * height_;
    if (f.width != width_ || f.height != height_ || f.colour.size() != pixels * 4 || f.depth.size() != pixels)
        return make_error(log_code::invalid_argument, which + " is " + std::to_string(f.width) + "x" + std::to_string(f.height) +
                                                          " (with its arrays); the pass composites " + std::to_string(width_) +
                                                          "x" + std::to_string(height_));
    layer& l = layers_[index];
    const auto colour = std::as_bytes(std::span(f.colour));
    const auto depth = std::as_bytes(std::span(f.depth));
    l.color_bytes.assign(colour.begin(), colour.end());
    l.depth_bytes.assign(depth.begin(), depth.end());
    l.fresh = true;
    return {};
}

status composite_pass::set_tile(std::uint32_t index, const image_rgba8& tile) {
    const std::string which = "composite pass '" + name() + "': tile " + std::to_string(index);
    if (mode_ != mode::tiles) return make_error(log_code::invalid_argument, which + ": the pass composites layers");
    if (index >= layers_.size())
        return make_error(log_code::out_of_range, which + ": the pass has " + std::to_string(layers_.size()) + " tiles");
    const tile_rect& r = rects_[index];
    if (tile.width != r.width || tile.height != r.height || tile.pixels.size() != std::size_t(r.width) * r.height * 4)
        return make_error(log_code::invalid_argument, which + " is " + std::to_string(tile.width) + "x" +
                                                          std::to_string(tile.height) + "; its rectangle is " +
                                                          std::to_string(r.width) + "x" + std::to_string(r.height));
    layer& l = layers_[index];
    const auto colour = std::as_bytes(std::span(tile.pixels));
    l.color_bytes.assign(colour.begin(), colour.end());
    l.fresh = true;
    return {};
}

std::uint32_t composite_pass::prepare(frame_context&) { return 1; }

void composite_pass::encode(frame_context& ctx) {
    command_stream& s = ctx.stream;
    const glm::mat4 identity(1.0f);
    write_instances(s, ctx, std::span(&identity, 1));
    for (layer& l : layers_) {  // the new pixels, outside the pass
        if (!l.fresh) continue;
        const tile_rect& r = rects_[&l - layers_.data()];
        s.update_texture({.texture = l.color, .x = 0, .y = 0, .width = r.width, .height = r.height, .data = s.add_data(l.color_bytes)});
        if (mode_ == mode::depth)
            s.update_texture({.texture = l.depth, .x = 0, .y = 0, .width = r.width, .height = r.height, .data = s.add_data(l.depth_bytes)});
        l.fresh = false;
    }
    s.begin_pass({.target = target,
                  .clear_flags = clear_color_bit | clear_depth_bit,
                  .clear_color = clear_color,
                  .clear_depth = 1.0f,
                  .label = s.add_text(name())});
    set_pass_camera(s, camera{}, glm::vec4(0.0f, 0.0f, float(width_), float(height_)));
    for (const layer& l : layers_) {
        const tile_rect& r = rects_[&l - layers_.data()];
        s.set_viewport({.x = std::int32_t(r.x), .y = std::int32_t(r.y), .width = std::int32_t(r.width), .height = std::int32_t(r.height)});
        l.drawable.draw(s, ctx, std::uint32_t(fullscreen_indices.size()), 1);
    }
    s.end_pass({});
}

}  // namespace pace
