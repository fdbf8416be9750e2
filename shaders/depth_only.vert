#version 450
#include "pace.glsl"

// Depth from the pass's camera and nothing else: the program of materials' "shadow" passes,
// drawn into a depth-only target by the shadow-map pass.
layout(location = PACE_POSITION) in vec3 position;
layout(location = PACE_INSTANCE_MODEL) in mat4 model;

void main() {
    gl_Position = pass.view_projection * model * vec4(position, 1.0);
}
