#version 450
#include "pace.glsl"

// Baking a metallic-roughness impostor's normal atlas (impostor_pbr_normal.frag): the mesh's
// normal and tangent turned with the instance, and its texture coordinates.
layout(location = PACE_POSITION) in vec3 position;
layout(location = PACE_NORMAL) in vec3 normal;
layout(location = PACE_UV) in vec2 uv;
layout(location = PACE_TANGENT) in vec4 tangent;
PACE_INSTANCE_TRANSFORM_INPUTS

layout(location = 0) out vec3 v_normal;
layout(location = 1) out vec4 v_tangent;
layout(location = 2) out vec2 v_uv;

void main() {
    v_normal = PACE_INSTANCE_NORMAL(normal);
    v_tangent = vec4(PACE_INSTANCE_NORMAL(tangent.xyz), tangent.w);
    v_uv = uv;
    gl_Position = pace_clip(PACE_INSTANCE_POINT(vec4(position, 1.0)));
}
