/// \file
/// The overlay (HUD) pass: text and panels in pixel coordinates from the target's top-left,
/// drawn over what earlier passes drew, with no depth test and alpha blending. Text becomes
/// quads through stb_easy_font; the quads go to a per-frame vertex ring in the frame's stream.
/// The application sets the text every frame (e.g. live frame statistics).
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "pace/device/backend.hpp"
#include "pace/passes/pass_drawable.hpp"
#include "pace/frame/render_pass.hpp"

namespace pace {

/// A pass that draws rectangles and text over the frame (the HUD).
class overlay_pass final : public render_pass {
public:
    static constexpr std::uint32_t default_max_quads = 8192;  ///< Quads a pass holds by default.

    /// Creates the pass's pipeline, vertex ring and index buffer on `b`, which must outlive it.
    static result<std::unique_ptr<overlay_pass>> create(backend& b, std::string name = "hud",
                                                        std::uint32_t max_quads = default_max_quads);

    render_target_handle target;  ///< {} = the default target

    /// Text at (x, y) pixels from the top-left (the top of its first line), `scale` times the
    /// font's 7-pixel capitals; '\n' starts a new line. Quads beyond max_quads are dropped.
    void add_text(glm::vec2 at, std::string_view text, glm::u8vec4 color, float scale = 1.0f);
    /// A filled rectangle from `from` to `to`, pixels from the top-left.
    void add_rect(glm::vec2 from, glm::vec2 to, glm::u8vec4 color);
    void clear();  ///< forget this frame's text and rectangles
    /// The size add_text would give `text` at `scale`, in pixels (for panels behind it).
    static glm::vec2 text_size(std::string_view text, float scale = 1.0f);
    /// Quads added this frame.
    std::uint32_t quads() const { return std::uint32_t(vertices_.size() / 4); }

    std::uint32_t prepare(frame_context& ctx) override;
    void encode(frame_context& ctx) override;

    /// One vertex of the overlay: position, texture coordinate and colour.
    struct vertex {  // stb_easy_font's vertex: position in pixels, then RGBA8
        /// pixels @{
        float x{}, y{}, z{};
        /// @}
        std::uint8_t color[4];  ///< RGBA8
    };
    static_assert(sizeof(vertex) == 16);

private:
    overlay_pass(std::string name, std::uint32_t max_quads, pass_drawable quads)
        : render_pass(std::move(name)), max_quads_(max_quads), quads_(std::move(quads)) {}

    std::uint32_t max_quads_;
    pass_drawable quads_;  ///< its vertex buffer is a per-frame ring the quads are written into
    std::vector<vertex> vertices_;
};

}  // namespace pace
