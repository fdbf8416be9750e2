#version 450
#include "pace.glsl"

layout(location = PACE_POSITION) in vec3 position;
layout(location = PACE_NORMAL) in vec3 normal;
PACE_INSTANCE_TRANSFORM_INPUTS
PACE_INSTANCE_TINT_INPUT

layout(location = 0) out vec3 v_normal;
layout(location = 1) flat out vec4 v_tint;

void main() {
    v_normal = PACE_INSTANCE_NORMAL(normal);
    v_tint = pace_instance_tint;
    gl_Position = pace_clip(PACE_INSTANCE_POINT(vec4(position, 1.0)));
}
