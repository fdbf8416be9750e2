#version 450
#include "pace.glsl"

// A sky by direction: from the horizon colour up to the zenith colour, the ground colour below
// the horizon.
PACE_UBO(1, 0, 1) uniform sky_block {
    vec4 zenith;
    vec4 horizon;
    vec4 ground;
} sky;

layout(location = 0) in vec3 v_direction;
layout(location = 0) out vec4 frag_color;

void main() {
    const float up = pace_normalize(v_direction).y;
    frag_color = up >= 0.0 ? fma(sky.zenith, vec4(up), sky.horizon * (1.0 - up)) : sky.ground;
}
