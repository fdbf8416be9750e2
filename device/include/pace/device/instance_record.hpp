/// \file
/// The per-instance record the queue writes into the frame's instance buffer (its layout:
/// instance_layout.h, shared with the shaders), and the inputs a pipeline may read from it.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

#include "pace/device/instance_layout.h"
#include "pace/base/math.hpp"
#include "pace/device/vertex_format.hpp"

namespace pace {

/// What a skinned program plays for one instance (instance_layout.h): clip `clip` at time
/// start + speed * t for the pass's time t (pass_constants::time), cross-faded into clip
/// `blend_clip` at the same time by `blend` (0: clip alone). Programs that do not skin ignore it.
struct instance_animation {
    std::uint16_t clip = 0;  ///< the clip played
    std::uint16_t blend_clip = 0;  ///< the clip cross-faded into
    float blend = 0.0f;  ///< how much of blend_clip, 0 to 1
    float start = 0.0f;  ///< the clip time, seconds, at pass time 0
    float speed = 1.0f;  ///< clip seconds per pass second
    /// Same animation.
    friend bool operator==(const instance_animation&, const instance_animation&) = default;
};

/// The record's clip word: clip in bits 0-11, the blend clip in 12-23, the blend as unorm8 in 24-31
/// (rounded half away from zero, as std::lround, without its call: it is built per instance).
inline std::uint32_t pack_clips(const instance_animation& a) {
    const float x = std::clamp(a.blend, 0.0f, 1.0f) * 255.0f;
    const auto whole = std::uint32_t(x);
    const std::uint32_t blend = whole + (x - float(whole) >= 0.5f ? 1u : 0u);  // the fraction is exact below 2^23
    return (std::uint32_t(a.clip) & 0xfffu) | (std::uint32_t(a.blend_clip) & 0xfffu) << 12 | blend << 24;
}

/// The 64 bytes the GPU reads per instance: three rows of the transform, a tint and the animation.
struct instance_record {
    glm::vec4 rows[3];                 ///< the model matrix's rows 0..2 (an affine transform)
    std::uint32_t tint = 0xffffffffu;  ///< RGBA8, r in the lowest byte; white leaves a colour as it is
    std::uint32_t clips = 0;           ///< pack_clips
    float start = 0.0f;  ///< the clip time, seconds, at pass time 0
    float speed = 0.0f;  ///< clip seconds per pass second
};
static_assert(sizeof(instance_record) == PACE_INSTANCE_STRIDE);
static_assert(offsetof(instance_record, rows) == PACE_INSTANCE_ROWS_OFFSET);
static_assert(offsetof(instance_record, tint) == PACE_INSTANCE_TINT_OFFSET);
static_assert(offsetof(instance_record, clips) == PACE_INSTANCE_CLIPS_OFFSET);
static_assert(offsetof(instance_record, start) == PACE_INSTANCE_TIME_OFFSET);

inline constexpr std::size_t instance_stride = PACE_INSTANCE_STRIDE;  ///< Bytes per instance record.
inline constexpr std::uint32_t white_tint = 0xffffffffu;  ///< A tint that leaves colours as they are.

/// The record of an affine `model` (its last row is taken to be 0 0 0 1).
inline instance_record make_instance_record(const glm::mat4& model, std::uint32_t tint = white_tint) {
    /// glm is column-major: row r is (m[0][r], m[1][r], m[2][r], m[3][r]).
    instance_record out;
    for (int r = 0; r < 3; ++r) out.rows[r] = {model[0][r], model[1][r], model[2][r], model[3][r]};
    out.tint = tint;
    return out;
}
/// The record of position, rotation and uniform scale: what a crowd's instance carries.
inline instance_record make_instance_record(const glm::vec3& position, const glm::quat& rotation, float scale,
                                            std::uint32_t tint) {
    const glm::mat3 r = glm::mat3_cast(rotation) * scale;
    instance_record out;
    for (int row = 0; row < 3; ++row) out.rows[row] = {r[0][row], r[1][row], r[2][row], position[row]};
    out.tint = tint;
    return out;
}
/// The same, playing an animation.
inline instance_record make_instance_record(const glm::vec3& position, const glm::quat& rotation, float scale,
                                            std::uint32_t tint, const instance_animation& animation) {
    instance_record out = make_instance_record(position, rotation, scale, tint);
    out.clips = pack_clips(animation);
    out.start = animation.start;
    out.speed = animation.speed;
    return out;
}
/// The arrays an instance set's records are built from, one element per instance: record i is
/// make_instance_record(positions[i], rotations[i], scales[i], tints[i], animations[i]).
struct set_record_arrays {
    const glm::vec3* positions = nullptr;  ///< where each instance is
    const glm::quat* rotations = nullptr;  ///< how each is turned
    const float* scales = nullptr;  ///< each one's uniform scale
    const std::uint32_t* tints = nullptr;  ///< each one's tint (RGBA8)
    const instance_animation* animations = nullptr;  ///< what each plays
};
/// The record's transform as a 4x4 matrix (the last row 0 0 0 1).
glm::mat4 to_matrix(const instance_record& record);

/// Packs a colour in [0, 1] to RGBA8 (round to nearest), and back.
std::uint32_t pack_tint(const glm::vec4& color);
/// The colour of an RGBA8 tint, each channel in [0, 1].
glm::vec4 unpack_tint(std::uint32_t tint);

/// The parts of the record a pipeline's program reads (pipeline_desc::instance_inputs): the
/// backends bind those attributes only.
namespace instance_input {
inline constexpr std::uint8_t transform = 1u << 0;  ///< the model matrix's rows
inline constexpr std::uint8_t tint = 1u << 1;  ///< the tint
inline constexpr std::uint8_t animation = 1u << 2;  ///< the clip word and its times
inline constexpr std::uint8_t standard = transform | tint;  ///< what an unskinned program reads
inline constexpr std::uint8_t all = transform | tint | animation;  ///< every part
}  // namespace instance_input

/// One vertex attribute of the record, as a backend declares it.
struct instance_attribute {
    std::uint32_t location{};  ///< its vertex attribute location (instance_layout.h)
    vertex_type type{};  ///< its type
    std::uint32_t offset{};  ///< bytes into the record
    std::uint8_t input{};  ///< the instance_input bit it belongs to
};
/// The record's attributes, in location order.
inline constexpr std::array<instance_attribute, 6> instance_attributes{{
    {PACE_INSTANCE_ROW0, vertex_type::float4, PACE_INSTANCE_ROWS_OFFSET + 0, instance_input::transform},
    {PACE_INSTANCE_ROW1, vertex_type::float4, PACE_INSTANCE_ROWS_OFFSET + 16, instance_input::transform},
    {PACE_INSTANCE_ROW2, vertex_type::float4, PACE_INSTANCE_ROWS_OFFSET + 32, instance_input::transform},
    {PACE_INSTANCE_TINT, vertex_type::unorm8x4, PACE_INSTANCE_TINT_OFFSET, instance_input::tint},
    {PACE_INSTANCE_CLIPS, vertex_type::uint1, PACE_INSTANCE_CLIPS_OFFSET, instance_input::animation},
    {PACE_INSTANCE_TIME, vertex_type::float2, PACE_INSTANCE_TIME_OFFSET, instance_input::animation},
}};

}  // namespace pace
