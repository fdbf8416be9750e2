#version 450
#include "pace.glsl"

// The composite pass's full-screen triangle over the viewport (a layer: the frame; a tile: its
// rectangle): clip-space corners (-1,-1), (3,-1), (-1,3) moved by the instance transform (the
// pass writes the identity); uv 0..1 spans the viewport, row 0 of the texture at v = 0 as the
// post pass reads its source.
layout(location = PACE_POSITION) in vec3 position;
PACE_INSTANCE_TRANSFORM_INPUTS

layout(location = 0) out vec2 v_uv;

void main() {
    const vec4 p = vec4(PACE_INSTANCE_POINT(vec4(position.xy, 0.0, 1.0)), 1.0);
    v_uv = fma(p.xy, vec2(0.5), vec2(0.5));
    gl_Position = vec4(p.xy, 0.0, 1.0);
}
