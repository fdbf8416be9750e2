// What the backend tests and conformance scenes draw with: resources made on one backend, and helpers that record
// plain command streams. The camera of `begin` maps x, y in [-1, 1] to the whole viewport and
// world z in [0, -10] to depth [0, 1]. A helper that fails records the first error; `run` then
// returns it, so a scene body reads as a list of draws.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "pace/device/backend.hpp"
#include "pace/frame/render_pass.hpp"
#include "pace/base/math.hpp"

namespace pace::test {

struct quad_vertex {
    glm::vec3 position;
    glm::vec2 uv;
};

class scene_kit {
public:
    scene_kit(backend& b, std::uint32_t width, std::uint32_t height) : b_(b), width_(width), height_(height) {}

    backend& get_backend() { return b_; }
    std::uint32_t width() const { return width_; }
    std::uint32_t height() const { return height_; }

    // Position (float3) and, when textured, uv (float2) interleaved as quad_vertex.
    pipeline_handle pipeline(const std::string& program, bool textured, cull_mode cull = cull_mode::none,
                             bool depth = true, blend_mode blend = blend_mode::opaque);
    pipeline_handle pipeline(const pipeline_desc& desc);
    parameter_block_handle color(glm::vec4 rgba, std::vector<texture_binding> textures = {});
    parameter_block_handle constants(std::span<const std::byte> bytes, std::vector<texture_binding> textures = {});
    // A quad from (x0, y0) to (x1, y1) at depth z, counter-clockwise; uv (0,0) at (x0, y0).
    buffer_handle quad(float x0, float y0, float x1, float y1, float z = -1.0f);
    // A triangle, padded to four vertices so it shares the quad index buffer (draw 3 indices).
    buffer_handle triangle(glm::vec2 a, glm::vec2 b, glm::vec2 c, float z = -1.0f);
    buffer_handle buffer(buffer_kind kind, std::span<const std::byte> bytes, const std::string& name);
    // RGBA8 texels, row 0 first.
    texture_handle texture(std::uint32_t w, std::uint32_t h, std::span<const std::uint8_t> texels, bool mipmaps);
    // A 2x2 texture: red, green (row 0) / blue, white (row 1).
    texture_handle checker(bool mipmaps = false);
    render_target_handle target(const render_target_desc& desc);

    // Begins a pass on `target` with the kit's camera over a w x h viewport (0 = the kit's size).
    void begin(command_stream& s, render_target_handle target, glm::vec4 clear,
               std::uint32_t clear_flags = clear_color_bit | clear_depth_bit, std::uint32_t w = 0,
               std::uint32_t h = 0);
    // Replaces the pass camera (e.g. a pixel-space orthographic one for an overlay).
    void set_camera(command_stream& s, const glm::mat4& projection, std::uint32_t w = 0, std::uint32_t h = 0);
    // One identity instance record (white), and the quad indices 0 1 2, 0 2 3 (u32).
    buffer_handle identity_instance();
    buffer_handle quad_indices();
    // One instance (identity) of a quad-indexed mesh.
    void draw(command_stream& s, pipeline_handle p, parameter_block_handle params, buffer_handle vertices,
              std::uint32_t index_count = 6);

    // Executes the stream and reads back `target`.
    result<image_rgba8> run(const command_stream& s, render_target_handle target = {});
    // Records a failure from outside the helpers (e.g. a renderer scene's own set-up).
    void fail(const error& e);
    bool failed() const { return failed_; }
    // Where the scenes drawn through the renderer cull their instance sets, and how many
    // (pass, set) pairs were culled on the GPU in the frames they drew.
    void set_culling(culling_mode mode) { culling_ = mode; }
    culling_mode culling() const { return culling_; }
    void note_gpu_sets(std::uint32_t n) { gpu_sets_ += n; }
    std::uint32_t gpu_sets() const { return gpu_sets_; }
    // Whether the scene was drawn through a renderer (which GPU culling would change).
    void note_renderer() { through_renderer_ = true; }
    bool through_renderer() const { return through_renderer_; }
    // Occlusion culling for the scenes that draw with it (with GPU culling), and the instances
    // their last frame hid.
    void set_occlusion(bool on) { occlusion_ = on; }
    bool occlusion() const { return occlusion_; }
    void note_occluded(std::uint32_t n) { occluded_ += n; }
    std::uint32_t occluded() const { return occluded_; }
    result<image_rgba8> read(render_target_handle target = {});

private:
    template <class T>
    T check(result<T> r);

    backend& b_;
    std::uint32_t width_, height_;
    buffer_handle identity_, indices_;
    bool failed_ = false;
    culling_mode culling_ = culling_mode::cpu;
    std::uint32_t gpu_sets_ = 0;
    bool through_renderer_ = false, occlusion_ = false;
    std::uint32_t occluded_ = 0;
    error first_error_;
};

// A colour as an RGBA8 target stores it (round to nearest).
rgba8 to_rgba8(glm::vec4 c);

// The kit's 2x2 checker as linear filtering samples it at uv (away from the border).
glm::vec4 bilinear_checker(glm::vec2 uv);

}  // namespace pace::test
