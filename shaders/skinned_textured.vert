#version 450
#include "pace.glsl"

// textured.vert with linear blend skinning first; shaded by textured.frag (its base texture
// is slot 0, so the palette is slot 1).
layout(location = PACE_POSITION) in vec3 position;
layout(location = PACE_UV) in vec2 uv;
layout(location = PACE_JOINTS) in uvec4 joints;
layout(location = PACE_WEIGHTS) in vec4 weights;
PACE_INSTANCE_TRANSFORM_INPUTS
PACE_INSTANCE_TINT_INPUT
PACE_INSTANCE_ANIMATION_INPUTS
PACE_TEXTURE(1, 2, 1) uniform sampler2D palette;

layout(location = 0) out vec2 v_uv;
layout(location = 1) flat out vec4 v_tint;

void main() {
    const mat3x4 skin = pace_skin_matrix(palette, joints, weights, pace_instance_clips, pace_instance_time);
    v_uv = uv;
    v_tint = pace_instance_tint;
    gl_Position = pace_clip(PACE_INSTANCE_POINT(vec4(pace_mul(vec4(position, 1.0), skin), 1.0)));
}
