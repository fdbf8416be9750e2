#version 450
#include "pace.glsl"

// The post-process pass's full-screen triangle: clip-space corners (-1,-1), (3,-1), (-1,3),
// moved by the instance transform (the pass writes the identity). uv 0..1 spans the screen, row 0
// of the source at v = 0 as on every backend.
layout(location = PACE_POSITION) in vec3 position;
PACE_INSTANCE_TRANSFORM_INPUTS

layout(location = 0) out vec2 v_uv;

void main() {
    const vec4 p = vec4(PACE_INSTANCE_POINT(vec4(position.xy, 0.0, 1.0)), 1.0);
    v_uv = fma(p.xy, vec2(0.5), vec2(0.5));
    gl_Position = vec4(p.xy, 0.0, 1.0);
}
