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

// A vertex's index in its mesh's vertex buffer (the draw's base vertex included, on both APIs).
#ifdef VULKAN
#define PACE_VERTEX_INDEX gl_VertexIndex
#else
#define PACE_VERTEX_INDEX gl_VertexID
#endif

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

// A normal texture's normal in the interpolated frame (MikkTSpace's per-pixel convention: the
// bitangent from the unnormalized normal and tangent, w its sign): texel (n + 1) / 2, its x and
// y times scale.
vec3 pace_mapped_normal(vec3 vn, vec4 tangent, vec3 texel, float scale) {
    const vec3 vt = tangent.xyz;
    const vec3 vb = pace_cross(vn, vt) * tangent.w;
    vec3 t = fma(texel, vec3(2.0), vec3(-1.0));
    t.xy *= scale;
    return pace_normalize(fma(vec3(t.z), vn, fma(vec3(t.y), vb, t.x * vt)));
}

// glTF 2.0's metallic-roughness BRDF (the specification's appendix B: GGX distribution, Smith
// height-correlated visibility, Schlick Fresnel, Lambert diffuse) under a sun (light_direction:
// towards it, unit, w its intensity; light_color) and a hemisphere ambient (sky above, ground
// below, mixed by the normal's height) that lights the diffuse colour plus f0 times the
// occlusion; emissive_factor * emissive_texel adds on top. n and v unit; linear colours in and
// out. Every product that feeds a sum is an fma: the two APIs' compilers would fuse it otherwise.
const float pace_pi = 3.14159265358979;
vec3 pace_metallic_roughness(vec3 base, float metallic, float roughness, float occlusion, vec3 n, vec3 v, vec4 light_direction,
                             vec3 light_color, vec3 sky, vec3 ground, vec3 emissive_factor, vec3 emissive_texel) {
    const float alpha = roughness * roughness, alpha2 = alpha * alpha;
    const vec3 l = light_direction.xyz;
    const vec3 h = pace_normalize(l + v);
    const float n_l = clamp(pace_dot3(n, l), 0.0, 1.0);
    const float n_v = clamp(pace_dot3(n, v), 1e-4, 1.0);
    const float n_h = clamp(pace_dot3(n, h), 0.0, 1.0);
    const float v_h = clamp(pace_dot3(v, h), 0.0, 1.0);
    const vec3 c_diff = base * (1.0 - metallic);
    const vec3 f0 = fma(base - vec3(0.04), vec3(metallic), vec3(0.04));
    const float schlick = pow(1.0 - v_h, 5.0);
    const vec3 fresnel = fma(vec3(1.0) - f0, vec3(schlick), f0);
    const float d_root = fma(n_h * n_h, alpha2 - 1.0, 1.0);
    const float distribution = alpha2 / (pace_pi * d_root * d_root);
    const float vis_l = n_l + sqrt(fma(1.0 - alpha2, n_l * n_l, alpha2));
    const float vis_v = n_v + sqrt(fma(1.0 - alpha2, n_v * n_v, alpha2));
    const float visibility = 1.0 / (vis_l * vis_v);
    const vec3 diffuse = (vec3(1.0) - fresnel) * c_diff * (1.0 / pace_pi);
    const vec3 brdf = fma(fresnel, vec3(distribution * visibility), diffuse);
    const vec3 sun = light_color * (light_direction.w * n_l);
    const vec3 hemisphere = fma(sky - ground, vec3(fma(n.y, 0.5, 0.5)), ground);
    const vec3 ambient = hemisphere * fma(base, vec3(1.0 - metallic), f0) * occlusion;
    const vec3 lit = fma(emissive_factor, emissive_texel, ambient);
    return fma(brdf, sun, lit);
}

// The sRGB transfer function, linear to encoded (for an 8-bit target).
vec3 pace_encode_srgb(vec3 c) {
    const vec3 lo = c * 12.92;
    const vec3 hi = fma(pow(c, vec3(1.0 / 2.4)), vec3(1.055), vec3(-0.055));
    return vec3(c.r <= 0.0031308 ? lo.r : hi.r, c.g <= 0.0031308 ? lo.g : hi.g, c.b <= 0.0031308 ? lo.b : hi.b);
}

// An impostor's corner (impostor.vert, impostor_pbr.vert): the quad faces the camera, turning
// about the instance's vertical axis and tilting up to it, showing the atlas view baked from
// the direction nearest the camera's as seen from the instance (views evenly around +Y, view 0
// from the front, +Z; rows of elevations above the horizon). position and uv are the quad's
// (in the mesh's units about the middle of its height: x across the view, y up it); atlas: x
// views, y the quad's centre height, z rows, w radians between rows; rows: the instance's.
struct pace_impostor {
    vec3 world;   // the corner, world space
    vec2 uv;      // in the atlas
    float scale;  // the instance's (uniform) scale
};
pace_impostor pace_impostor_place(vec3 position, vec2 uv, vec4 atlas, vec4 row0, vec4 row1, vec4 row2) {
    const vec3 origin = vec3(row0.w, row1.w, row2.w);
    const vec3 column0 = vec3(row0.x, row1.x, row2.x);
    const vec3 column1 = vec3(row0.y, row1.y, row2.y);
    const vec3 column2 = vec3(row0.z, row1.z, row2.z);
    const float scale = pace_length(column0);
    const vec3 up = column1 / scale;  // the instance's vertical axis
    const vec3 centre = fma(column1, vec3(atlas.y), origin);
    const vec3 to_eye = pass.camera_position.xyz - centre;
    // The view: the direction to the eye in the instance's own frame, as an angle about +Y and
    // an elevation above its horizon.
    const vec3 local = vec3(pace_dot3(column0, to_eye), pace_dot3(column1, to_eye), pace_dot3(column2, to_eye));
    const float views = atlas.x;
    const float step = 6.28318530718 / views;
    const float view = mod(floor(atan(local.x, local.z) / step + 0.5) + views, views);
    const float elevation = atan(local.y, sqrt(fma(local.z, local.z, local.x * local.x)));
    const float row = clamp(floor(elevation / max(atlas.w, 1e-6) + 0.5), 0.0, atlas.z - 1.0);
    // Facing the eye about the axis, tilted up to the row's elevation (the view's, not the
    // eye's: the quad stands as the baked view's camera saw it): across, perpendicular to the
    // axis and the direction to the eye (an eye straight above keeps the instance's own +X).
    vec3 right = pace_cross(up, to_eye);
    right = pace_dot3(right, right) > 1e-12 ? pace_normalize(right) : pace_normalize(column0);
    const vec3 towards = pace_cross(right, up);  // horizontal, towards the eye
    const float tilt = row * atlas.w;
    const vec3 view_up = fma(up, vec3(cos(tilt)), -(towards * sin(tilt)));
    const vec3 world = fma(fma(right, vec3(position.x), view_up * position.y), vec3(scale), centre);
    return pace_impostor(world, vec2((view + uv.x) / views, (row + uv.y) / atlas.z), scale);
}

// Morph targets (animation_bake.hpp: morph_deltas, and the palette's weights after the joints):
// the vertex's position and normal plus each target's deltas times the instance's weight of it
// at its clip's frames (less the rest weights the mesh holds), cross-faded as pace_skin_matrix
// does; before skinning. A mesh without targets says 0 in texel 0 and costs one fetch.
struct pace_morphed {
    vec3 position;
    vec3 normal;
};
float pace_clip_morph(sampler2D palette, pace_clip_frames f, int texel, int k) {
    const float a = texelFetch(palette, ivec2(texel, f.row0), 0)[k], b = texelFetch(palette, ivec2(texel, f.row1), 0)[k];
    return fma(b, f.weight, a * (1.0 - f.weight));
}
pace_morphed pace_morph(sampler2D palette, sampler2D deltas, int vertex, vec3 position, vec3 normal, uint clips, vec2 start_speed) {
    pace_morphed m = pace_morphed(position, normal);
    const vec4 info = texelFetch(deltas, ivec2(0, 0), 0);
    const int targets = int(info.x), first = int(info.y), width = textureSize(deltas, 0).x;
    if (targets == 0) return m;
    const float time = fma(start_speed.y, pass.time.x, start_speed.x);
    const pace_clip_frames f = pace_frames_at(palette, clips & 0xfffu, time);
    const float blend = float(clips >> 24) / 255.0;
    const pace_clip_frames g = pace_frames_at(palette, (clips >> 12) & 0xfffu, time);
    for (int t = 0; t < targets; ++t) {
        float w = pace_clip_morph(palette, f, first + t / 4, t % 4);
        if (blend > 0.0) w = fma(pace_clip_morph(palette, g, first + t / 4, t % 4), blend, w * (1.0 - blend));
        if (w == 0.0) continue;
        const int at = 1 + 2 * (vertex * targets + t);
        m.position = fma(texelFetch(deltas, ivec2(at % width, at / width), 0).xyz, vec3(w), m.position);
        m.normal = fma(texelFetch(deltas, ivec2((at + 1) % width, (at + 1) / width), 0).xyz, vec3(w), m.normal);
    }
    return m;
}
