#version 450
#include "pace.glsl"

// The unit normal, each component from [-1, 1] to [0, 1]; alpha 1 where the mesh covers.
layout(location = 0) in vec3 v_normal;
layout(location = 0) out vec4 frag_color;

void main() {
    frag_color = vec4(fma(pace_normalize(v_normal), vec3(0.5), vec3(0.5)), 1.0);
}
