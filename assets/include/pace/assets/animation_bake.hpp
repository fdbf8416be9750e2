/// \file
/// Baking a skeleton's clips into a bone-matrix palette: one RGBA32F texture a skinned program
/// reads (shaders/pace.glsl, pace_skin_matrix), so that every instance plays its own clip at its
/// own time and the CPU never touches a joint while drawing.
/// 
/// Layout: row 0 is the clip table, texel c = (first row, frames, frames per second, looping).
/// Each sampled frame is one row after it, three texels per joint: the rows of the joint
/// matrix's upper 3x4 part. A looping clip of duration d is sampled at n = round(d * rate)
/// frames k * d / n (the frame after the last is the first again); a clamped one at n + 1 frames,
/// its end included. The shader interpolates linearly between the two frames around the time.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pace/device/instance_layout.h"
#include "pace/base/result.hpp"
#include "pace/assets/skeleton.hpp"
#include "pace/device/texture.hpp"

namespace pace {

/// How clips are sampled into a palette: the rate and whether clips loop.
struct bake_options {
    float rate = 30.0f;  ///< frames per second sampled
    bool loop = true;    ///< every clip loops (else each holds its last frame)
};

/// One clip of a baked palette: where its frames start, how many, and its rate.
struct baked_clip {
    std::string name{};  ///< the clip's name, as the model names it
    std::uint32_t first_row = 0;  ///< the palette row of its frame 0
    std::uint32_t frames = 0;  ///< frames sampled
    float frames_per_second = 0.0f;  ///< frames per clip second (0: one pose)
    bool loop = true;  ///< whether it loops (else it holds its last frame)
    float duration = 0.0f;  ///< seconds
};

/// A model's clips baked into one texture of joint matrices that skinned programs read.
struct animation_palette {
    std::uint32_t joints = 0;  ///< joints per frame (three texels each)
    /// Morph targets per frame: their weights less the rest weights, four a texel, after the joints.
    std::uint32_t morph_targets = 0;
    /// the texture's size, texels @{
    std::uint32_t width = 0, height = 0;
    /// @}
    std::vector<baked_clip> clips{};  ///< the clips baked, in the model's order
    std::vector<glm::vec4> texels{};  ///< width * height, row 0 first

    /// The palette as an RGBA32F texture named `name`, one mip level.
    texture_desc texture(std::string name) const;
    /// The joint matrices of frame `frame` of clip `clip`, as the palette holds them.
    std::vector<glm::mat4> frame(std::uint32_t clip, std::uint32_t frame) const;
    /// What the shader computes for a clip at a clip time: the two frames around it, blended.
    std::vector<glm::mat4> at(std::uint32_t clip, float time) const;
    /// The morph weights (less the rest weights) of frame `frame` of clip `clip`.
    std::vector<float> morphs(std::uint32_t clip, std::uint32_t frame) const;
};

inline constexpr std::uint64_t max_bake_samples = 1ull << 26;  ///< channel evaluations a bake may make (channels x rows)
inline constexpr std::uint32_t max_palette_side = 16384;  ///< texels: the texture size both backends allow

/// The corners of the box every baked frame of `clip` (of every clip, when none) poses `mesh`
/// within, added to its pose_points: its bounds (and so its culling) include every pose.
void add_pose_points(mesh_data& mesh, const animation_palette& palette, std::optional<std::uint32_t> clip = std::nullopt);

/// A mesh's morph targets as skinned_pbr reads them (pace_morph in shaders/pace.glsl): texel 0
/// holds (targets, the palette texel of the first weights, 0, 0); texel 1 + 2 (v * targets + t)
/// is target t's position delta of vertex v, the next its normal delta, row after row of `width`.
struct morph_deltas {
    std::uint32_t targets = 0;  ///< morph targets
    /// the texture's size, texels @{
    std::uint32_t width = 1, height = 1;
    /// @}
    std::vector<glm::vec4> texels{glm::vec4(0.0f)};  ///< width * height
    /// As an RGBA32F texture named `name`.
    texture_desc texture(std::string name) const;
};
/// The deltas of `mesh` whose palette has `joints` joints (no targets: texel 0 alone, which says so).
result<morph_deltas> bake_morph_deltas(const mesh_data& mesh, std::uint32_t joints);

/// Every clip of the model (at least one; with none, its rest pose as one clip "rest").
result<animation_palette> bake_palette(const skeleton& s, const std::vector<animation_clip>& clips,
                                       const bake_options& options = {});

}  // namespace pace
