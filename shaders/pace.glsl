// Declarations shared by every Pace program. The build splices this file in place of
// `#include "pace.glsl"` (with #line directives, so messages keep each file's own lines).
// Vulkan has descriptor sets; GL has one namespace of binding points: the macros map
// (set, binding) to the GL binding, so one source serves both APIs.
// Storage buffers (bind_storage's slots 0 to 7) are set 2 on Vulkan and GL's own binding points.
#ifdef VULKAN
#define PACE_UBO(set_, binding_, gl_binding_) layout(std140, set = set_, binding = binding_)
#define PACE_TEXTURE(set_, binding_, gl_unit_) layout(set = set_, binding = binding_)
#define PACE_STORAGE(slot_) layout(std430, set = 2, binding = slot_)
#else
#define PACE_UBO(set_, binding_, gl_binding_) layout(std140, binding = gl_binding_)
#define PACE_TEXTURE(set_, binding_, gl_unit_) layout(binding = gl_unit_)
#define PACE_STORAGE(slot_) layout(std430, binding = slot_)
#endif

// Vertex attribute locations (vertex_semantic).
#define PACE_POSITION 0
#define PACE_NORMAL 1
#define PACE_UV 2
#define PACE_COLOR 3
#define PACE_JOINTS 10  // a skinned vertex's four joints (uvec4) and their weights (vec4)
#define PACE_WEIGHTS 11
#define PACE_TANGENT 12  // a normal-mapped vertex's tangent (xyz) and its bitangent's sign (w)

// The instance record (device/include/pace/device/instance_layout.h, spliced in by the build): a vertex
// shader declares the parts it reads with these macros, as its pipeline's instance_inputs do.
#include "instance_layout.h"
#define PACE_INSTANCE_TRANSFORM_INPUTS                                    \
    layout(location = PACE_INSTANCE_ROW0) in vec4 pace_instance_row0; \
    layout(location = PACE_INSTANCE_ROW1) in vec4 pace_instance_row1; \
    layout(location = PACE_INSTANCE_ROW2) in vec4 pace_instance_row2;
#define PACE_INSTANCE_TINT_INPUT layout(location = PACE_INSTANCE_TINT) in vec4 pace_instance_tint;
// The animation an instance plays (a skinned program's): its clip word and (start, speed).
#define PACE_INSTANCE_ANIMATION_INPUTS                                   \
    layout(location = PACE_INSTANCE_CLIPS) in uint pace_instance_clips; \
    layout(location = PACE_INSTANCE_TIME) in vec2 pace_instance_time;

// Arithmetic in one fixed order. GL compiles this GLSL in its driver and Vulkan the SPIR-V
// glslang makes of it; the two front ends order and fuse the products of dot(), normalize() and
// matrix products differently, which moves a vertex by an ulp, flips depth ties between the
// overlapping triangles of a figure and changes the last bit of its shading. Every program
// that places geometry or lights it uses these, so both APIs compute the same bits.
float pace_dot3(vec3 a, vec3 b) { return fma(a.z, b.z, fma(a.y, b.y, a.x * b.x)); }
float pace_dot4(vec4 a, vec4 b) { return fma(a.w, b.w, fma(a.z, b.z, fma(a.y, b.y, a.x * b.x))); }
float pace_length(vec3 v) { return sqrt(pace_dot3(v, v)); }
vec3 pace_normalize(vec3 v) { return v * inversesqrt(pace_dot3(v, v)); }
vec3 pace_cross(vec3 a, vec3 b) { return fma(a.yzx, b.zxy, -(a.zxy * b.yzx)); }
// m * v, column by column.
vec4 pace_mul(mat4 m, vec4 v) { return fma(m[3], vec4(v.w), fma(m[2], vec4(v.z), fma(m[1], vec4(v.y), m[0] * v.x))); }
// v * m for a 3x4 matrix: the point or direction v through the rows the columns of m hold.
vec3 pace_mul(vec4 v, mat3x4 m) { return vec3(pace_dot4(v, m[0]), pace_dot4(v, m[1]), pace_dot4(v, m[2])); }

// The model matrix applied to a point (w = 1) or a direction (w = 0), and its linear part to a
// normal (instances carry rotations, translations and uniform scales, so normals stay
// perpendicular; the fragment shader renormalizes). Every program that places geometry uses
// PACE_INSTANCE_POINT, so two material passes at equal depth meet exactly the same depths.
#define PACE_INSTANCE_POINT(p) \
    vec3(pace_dot4(pace_instance_row0, (p)), pace_dot4(pace_instance_row1, (p)), pace_dot4(pace_instance_row2, (p)))
#define PACE_INSTANCE_NORMAL(n) \
    vec3(pace_dot3(pace_instance_row0.xyz, (n)), pace_dot3(pace_instance_row1.xyz, (n)), pace_dot3(pace_instance_row2.xyz, (n)))

// The pass's camera (device/include/pace/device/pass_constants.hpp).
PACE_UBO(0, 0, 0) uniform pass_block {
    mat4 view;
    mat4 projection;
    mat4 view_projection;
    vec4 camera_position;
    vec4 viewport;
    vec4 time;  // x: seconds, the clock animations play by
} pass;

// A world-space point in the pass's clip space.
vec4 pace_clip(vec3 world) { return pace_mul(pass.view_projection, vec4(world, 1.0)); }

// Skinning from a baked bone palette (assets/include/pace/assets/animation_bake.hpp): an RGBA32F
// texture whose row 0 is the clip table, texel c = (first row, frames, frames per second,
// looping), and each row after it one sampled frame, three texels per joint (the rows of the
// joint's 3x4 matrix). A skinned vertex shader reads its instance's clips at the pass's time:
//     mat3x4 skin = pace_skin_matrix(palette, joints, weights, pace_instance_clips, pace_instance_time);
//     vec3 p = pace_mul(vec4(position, 1.0), skin);  // then PACE_INSTANCE_POINT as ever
struct pace_clip_frames {
    int row0, row1;  // the palette rows of the frames before and after the time
    float weight;    // of row1
};

pace_clip_frames pace_frames_at(sampler2D palette, uint clip, float time) {
    const vec4 c = texelFetch(palette, ivec2(int(clip), 0), 0);
    const float frames = c.y;
    float f = time * c.z;
    f = c.w > 0.5 ? f - frames * floor(f / frames) : clamp(f, 0.0, frames - 1.0);
    const float f0 = min(floor(f), frames - 1.0);
    const float f1 = c.w > 0.5 ? (f0 + 1.0 >= frames ? 0.0 : f0 + 1.0) : min(f0 + 1.0, frames - 1.0);
    return pace_clip_frames(int(c.x + f0), int(c.x + f1), f - f0);
}

mat3x4 pace_palette_joint(sampler2D palette, int row, uint joint) {
    const int x = int(joint) * 3;
    return mat3x4(texelFetch(palette, ivec2(x, row), 0), texelFetch(palette, ivec2(x + 1, row), 0),
                  texelFetch(palette, ivec2(x + 2, row), 0));
}

// Linear blend skinning at one clip's frames: each influence's matrix blended between the frames.
mat3x4 pace_clip_skin(sampler2D palette, pace_clip_frames f, uvec4 joints, vec4 weights) {
    mat3x4 m = mat3x4(0.0);
    for (int i = 0; i < 4; ++i) {
        if (weights[i] == 0.0) continue;
        const mat3x4 a = pace_palette_joint(palette, f.row0, joints[i]);
        const mat3x4 b = pace_palette_joint(palette, f.row1, joints[i]);
        for (int c = 0; c < 3; ++c) m[c] = fma(fma(b[c], vec4(f.weight), a[c] * (1.0 - f.weight)), vec4(weights[i]), m[c]);
    }
    return m;
}

// The instance's clip at its time start + speed * pass time, cross-faded into its blend clip.
mat3x4 pace_skin_matrix(sampler2D palette, uvec4 joints, vec4 weights, uint clips, vec2 start_speed) {
    const float time = start_speed.x + start_speed.y * pass.time.x;
    mat3x4 m = pace_clip_skin(palette, pace_frames_at(palette, clips & 0xfffu, time), joints, weights);
    const float blend = float(clips >> 24) / 255.0;
    if (blend > 0.0) {
        const mat3x4 b = pace_clip_skin(palette, pace_frames_at(palette, (clips >> 12) & 0xfffu, time), joints, weights);
        for (int c = 0; c < 3; ++c) m[c] = fma(b[c], vec4(blend), m[c] * (1.0 - blend));
    }
    return m;
}
