#version 450
#include "pace.glsl"

// Lambert diffuse under one directional light, plus a constant ambient term; the material's
// colour times the instance's tint.
PACE_UBO(1, 0, 1) uniform material_block {
    vec4 color;
    vec4 light_direction;  // xyz: towards the light, world space, unit length; w: ambient
} material;

layout(location = 0) in vec3 v_normal;
layout(location = 1) flat in vec4 v_tint;
layout(location = 0) out vec4 frag_color;

void main() {
    float diffuse = max(pace_dot3(pace_normalize(v_normal), material.light_direction.xyz), 0.0);
    float light = fma(1.0 - material.light_direction.w, diffuse, material.light_direction.w);
    const vec4 color = material.color * v_tint;
    frag_color = vec4(color.rgb * light, color.a);
}
