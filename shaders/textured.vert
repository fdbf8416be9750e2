#version 450
#include "pace.glsl"

layout(location = PACE_POSITION) in vec3 position;
layout(location = PACE_UV) in vec2 uv;
PACE_INSTANCE_TRANSFORM_INPUTS
PACE_INSTANCE_TINT_INPUT

layout(location = 0) out vec2 v_uv;
layout(location = 1) flat out vec4 v_tint;

void main() {
    v_uv = uv;
    v_tint = pace_instance_tint;
    gl_Position = pace_clip(PACE_INSTANCE_POINT(vec4(position, 1.0)));
}
