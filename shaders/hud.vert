#version 450
#include "pace.glsl"

// The overlay: positions in pixels from the top-left, one colour per vertex (stb_easy_font's
// layout), moved by the instance's transform (the overlay pass writes the identity); the pass's
// projection maps pixels to clip space.
layout(location = PACE_POSITION) in vec3 position;
layout(location = PACE_COLOR) in vec4 color;
PACE_INSTANCE_TRANSFORM_INPUTS

layout(location = 0) out vec4 v_color;

void main() {
    v_color = color;
    gl_Position = pace_mul(pass.projection, vec4(PACE_INSTANCE_POINT(vec4(position.xy, 0.0, 1.0)), 1.0));
}
