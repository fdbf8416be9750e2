#version 450
#include "pace.glsl"

layout(location = PACE_POSITION) in vec3 position;
layout(location = PACE_UV) in vec2 uv;
layout(location = PACE_INSTANCE_MODEL) in mat4 model;

layout(location = 0) out vec2 v_uv;

void main() {
    v_uv = uv;
    gl_Position = pass.view_projection * model * vec4(position, 1.0);
}
