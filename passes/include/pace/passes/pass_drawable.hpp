/// \file
/// What a pass that draws its own geometry owns and records: the sky box's cube, the overlay's
/// quads, the debug pass's wire cube. A pass_drawable is a pipeline, a vertex and an index buffer
/// and optionally a parameter block, made on a backend and destroyed with it; draw() records the
/// binds and the one instanced draw. The free functions record what every such pass also needs:
/// its transforms in the frame's instance buffer, and its camera as the pass constants.
#pragma once

#include <array>
#include <optional>
#include <span>

#include "pace/device/backend.hpp"
#include "pace/frame/camera.hpp"
#include "pace/frame/render_pass.hpp"

namespace pace {

/// One triangle over the whole viewport (clip space), counter-clockwise, no diagonal seam: what
/// the post-process and composite passes draw.
inline constexpr std::array<glm::vec3, 3> fullscreen_corners = {{{-1, -1, 0}, {3, -1, 0}, {-1, 3, 0}}};
inline constexpr std::array<std::uint32_t, 3> fullscreen_indices = {0, 1, 2};  ///< The fullscreen triangle's indices.

/// The resources a built-in pass draws with, made and released together.
class pass_drawable {
public:
    /// What a pass drawable is made of: pipeline, vertex and index buffers.
    struct desc {
        pipeline_desc pipeline{};  ///< what it draws with
        buffer_desc vertices{};  ///< its vertices
        buffer_desc indices{};  ///< its indices (u32)
        std::optional<parameter_block_desc> parameters{};  ///< its constants and textures, if any
    };
    /// Makes the pass drawable's resources on `b`; the first error names the resource.
    static result<pass_drawable> create(backend& b, const desc& d);

    /// Takes the other's resources; it holds none after.
    pass_drawable(pass_drawable&& other) noexcept;
    pass_drawable& operator=(pass_drawable&&) = delete;
    pass_drawable(const pass_drawable&) = delete;
    ~pass_drawable();

    /// Its vertex buffer.
    buffer_handle vertices() const { return vertices_; }
    /// Binds the pipeline, the buffers, the parameters (if any) and the frame's instances, and
    /// draws `index_count` indices (u32) for `instance_count` instances from the pass's first instance.
    void draw(command_stream& s, const frame_context& ctx, std::uint32_t index_count, std::uint32_t instance_count) const;

private:
    explicit pass_drawable(backend& b) : backend_(&b) {}

    backend* backend_;
    pipeline_handle pipeline_;
    buffer_handle vertices_, indices_;
    parameter_block_handle parameters_;
};

/// Writes `transforms` (as instance records, white) into the frame's instance buffer at the pass's
/// first instance: in place
/// into its mapped memory, or by an update_buffer command (outside a pass).
void write_instances(command_stream& s, const frame_context& ctx, std::span<const glm::mat4> transforms);
/// Sets the pass constants to `cam` and the viewport (x, y, width, height in pixels).
void set_pass_camera(command_stream& s, const camera& cam, glm::vec4 viewport, float time = 0.0f);

}  // namespace pace
