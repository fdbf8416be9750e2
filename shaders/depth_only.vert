#version 450
#include "pace.glsl"

// Depth from the pass's camera and nothing else: the program of materials' "shadow" passes,
// drawn into a depth-only target by the shadow-map pass.
layout(location = PACE_POSITION) in vec3 position;
PACE_INSTANCE_TRANSFORM_INPUTS

void main() {
    gl_Position = pace_clip(PACE_INSTANCE_POINT(vec4(position, 1.0)));
}
