#version 450
#include "pace.glsl"

// The unit normal, each component from [-1, 1] to [0, 1]; alpha 1 where the mesh covers.
layout(location = 0) in vec3 v_normal;
layout(location = 0) out vec4 frag_color;

void main() {
    frag_color = vec4(normalize(v_normal) * 0.5 + 0.5, 1.0);
}
