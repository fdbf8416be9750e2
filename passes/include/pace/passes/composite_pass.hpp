/// \file
/// The composite pass: renderings of one frame made apart (on other devices, or other processes)
/// put together on this backend, as composite.hpp does on the CPU, to the same bits.
/// 
/// Layers (sort-last): each layer's colour (RGBA8) and depth (r32f) textures, drawn in layer
/// order as a full-screen triangle that writes the layer's depth as its own, depth test less, over
/// the target cleared to clear_color and depth 1: per pixel the nearest layer, the first on a tie,
/// and the clear where no layer drew. Tiles (sort-first): each tile's colour drawn into its
/// rectangle of the frame.
/// 
/// set_layer() and set_tile() give the pixels of the next frame; the pass copies them into its
/// textures in the frame's stream (update_texture), so the frame shows them once it executes.
#pragma once

#include <memory>
#include <vector>

#include "pace/device/backend.hpp"
#include "pace/composite/composite.hpp"
#include "pace/passes/pass_drawable.hpp"
#include "pace/frame/render_pass.hpp"

namespace pace {

/// A pass that composites layers by depth, or tiles by place, on the device.
class composite_pass final : public render_pass {
public:
    /// What it composites: layers by depth (sort-last) or tiles by place (sort-first).
    enum class mode : std::uint8_t { depth, tiles };
    /// `count` layers of width x height, or `count` tiles of the rectangles split_into_tiles gives
    /// for a frame of width x height. `b` must outlive the pass.
    static result<std::unique_ptr<composite_pass>> create(backend& b, mode m, std::uint32_t count, std::uint32_t width,
                                                          std::uint32_t height, std::string name = "composite");
    ~composite_pass() override;

    /// Layer `index`'s colour and depth for the next frame (mode::depth); an error naming the
    /// layer for a wrong index or size.
    status set_layer(std::uint32_t index, const depth_frame& layer);
    /// Tile `index`'s colour (mode::tiles), the size of its rectangle (tiles()).
    status set_tile(std::uint32_t index, const image_rgba8& tile);
    /// The tiles' rectangles (mode::tiles).
    const std::vector<tile_rect>& tiles() const { return rects_; }

    render_target_handle target;  ///< {} = the default target (the frame)
    glm::vec4 clear_color{0.0f, 0.0f, 0.0f, 1.0f};  ///< what pixels no layer covers get

    std::uint32_t prepare(frame_context& ctx) override;
    void encode(frame_context& ctx) override;

private:
    struct layer {
        texture_handle color{}, depth{};
        pass_drawable drawable;
        std::vector<std::byte> color_bytes{}, depth_bytes{};  ///< what the next frame copies in
        bool fresh = false;
    };
    composite_pass(backend& b, std::string name, mode m) : render_pass(std::move(name)), backend_(b), mode_(m) {}

    backend& backend_;
    mode mode_;
    std::uint32_t width_ = 0, height_ = 0;
    std::vector<tile_rect> rects_;
    std::vector<layer> layers_;
};

}  // namespace pace
