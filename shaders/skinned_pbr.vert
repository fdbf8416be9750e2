#version 450
#include "pace.glsl"

// pbr.vert with the mesh's morph targets (pace_morph) and linear blend skinning (pace_skin_matrix)
// first; shaded by pbr.frag, whose five material textures take slots 0 to 4, so the palette is
// slot 5 and the morph deltas slot 6.
layout(location = PACE_POSITION) in vec3 position;
layout(location = PACE_NORMAL) in vec3 normal;
layout(location = PACE_UV) in vec2 uv;
layout(location = PACE_TANGENT) in vec4 tangent;
layout(location = PACE_JOINTS) in uvec4 joints;
layout(location = PACE_WEIGHTS) in vec4 weights;
PACE_INSTANCE_TRANSFORM_INPUTS
PACE_INSTANCE_TINT_INPUT
PACE_INSTANCE_ANIMATION_INPUTS
PACE_TEXTURE(1, 6, 5) uniform sampler2D palette;
PACE_TEXTURE(1, 7, 6) uniform sampler2D morph_deltas;  // the mesh's morph targets (pace_morph)

layout(location = 0) out vec3 v_world;
layout(location = 1) out vec3 v_normal;
layout(location = 2) out vec4 v_tangent;
layout(location = 3) out vec2 v_uv;
layout(location = 4) flat out vec4 v_tint;

void main() {
    const pace_morphed m = pace_morph(palette, morph_deltas, PACE_VERTEX_INDEX, position, normal, pace_instance_clips, pace_instance_time);
    const mat3x4 skin = pace_skin_matrix(palette, joints, weights, pace_instance_clips, pace_instance_time);
    v_world = PACE_INSTANCE_POINT(vec4(pace_mul(vec4(m.position, 1.0), skin), 1.0));
    v_normal = PACE_INSTANCE_NORMAL(pace_mul(vec4(m.normal, 0.0), skin));
    v_tangent = vec4(PACE_INSTANCE_NORMAL(pace_mul(vec4(tangent.xyz, 0.0), skin)), tangent.w);
    v_uv = uv;
    v_tint = pace_instance_tint;
    gl_Position = pace_clip(v_world);
}
