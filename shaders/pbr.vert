#version 450
#include "pace.glsl"

// The metallic-roughness family's vertex stage (shaded by pbr.frag): the world position, the
// normal and tangent turned with the instance, the texture coordinates and the tint.
layout(location = PACE_POSITION) in vec3 position;
layout(location = PACE_NORMAL) in vec3 normal;
layout(location = PACE_UV) in vec2 uv;
layout(location = PACE_TANGENT) in vec4 tangent;
PACE_INSTANCE_TRANSFORM_INPUTS
PACE_INSTANCE_TINT_INPUT

layout(location = 0) out vec3 v_world;
layout(location = 1) out vec3 v_normal;
layout(location = 2) out vec4 v_tangent;
layout(location = 3) out vec2 v_uv;
layout(location = 4) flat out vec4 v_tint;

void main() {
    v_world = PACE_INSTANCE_POINT(vec4(position, 1.0));
    v_normal = PACE_INSTANCE_NORMAL(normal);
    v_tangent = vec4(PACE_INSTANCE_NORMAL(tangent.xyz), tangent.w);
    v_uv = uv;
    v_tint = pace_instance_tint;
    gl_Position = pace_clip(v_world);
}
