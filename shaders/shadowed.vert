#version 450
#include "pace.glsl"

// Lambert with a base texture and a shadow map: the world position goes to the fragment shader,
// which looks it up in the light's depth.
layout(location = PACE_POSITION) in vec3 position;
layout(location = PACE_NORMAL) in vec3 normal;
layout(location = PACE_UV) in vec2 uv;
PACE_INSTANCE_TRANSFORM_INPUTS
PACE_INSTANCE_TINT_INPUT

layout(location = 0) out vec3 v_normal;
layout(location = 1) out vec3 v_world;
layout(location = 2) out vec2 v_uv;
layout(location = 3) flat out vec4 v_tint;

void main() {
    v_normal = PACE_INSTANCE_NORMAL(normal);
    v_world = PACE_INSTANCE_POINT(vec4(position, 1.0));
    v_uv = uv;
    v_tint = pace_instance_tint;
    // The same expression as flat_color.vert, so a second material pass drawn with that program
    // at equal depth (a coat) meets exactly these depths. (An invariant qualifier would say so
    // to the compiler, but Mesa's SPIR-V reader warns about it on gl_PerVertex.)
    gl_Position = pace_clip(PACE_INSTANCE_POINT(vec4(position, 1.0)));
}
