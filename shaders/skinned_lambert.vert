#version 450
#include "pace.glsl"

// lambert.vert with linear blend skinning first (pace_skin_matrix): four joints a vertex, the
// instance's clip at its time, then the instance transform. Shaded by lambert.frag.
layout(location = PACE_POSITION) in vec3 position;
layout(location = PACE_NORMAL) in vec3 normal;
layout(location = PACE_JOINTS) in uvec4 joints;
layout(location = PACE_WEIGHTS) in vec4 weights;
PACE_INSTANCE_TRANSFORM_INPUTS
PACE_INSTANCE_TINT_INPUT
PACE_INSTANCE_ANIMATION_INPUTS
PACE_TEXTURE(1, 1, 0) uniform sampler2D palette;

layout(location = 0) out vec3 v_normal;
layout(location = 1) flat out vec4 v_tint;

void main() {
    const mat3x4 skin = pace_skin_matrix(palette, joints, weights, pace_instance_clips, pace_instance_time);
    v_normal = PACE_INSTANCE_NORMAL(pace_mul(vec4(normal, 0.0), skin));
    v_tint = pace_instance_tint;
    gl_Position = pace_clip(PACE_INSTANCE_POINT(vec4(pace_mul(vec4(position, 1.0), skin), 1.0)));
}
