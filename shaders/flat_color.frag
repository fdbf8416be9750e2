#version 450
#include "pace.glsl"

// One colour per material, alpha included (blending is the pipeline's choice), times the
// instance's tint.
PACE_UBO(1, 0, 1) uniform material_block {
    vec4 color;
} material;

layout(location = 0) flat in vec4 v_tint;
layout(location = 0) out vec4 frag_color;

void main() {
    frag_color = material.color * v_tint;
}
