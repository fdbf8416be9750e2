#version 450
#include "pace.glsl"

// The normal atlas of a metallic-roughness bake: the material's normal texture applied as
// pbr.frag applies it (pace_mapped_normal), the unit normal from [-1, 1] to [0, 1]; alpha 1.
PACE_UBO(1, 0, 1) uniform material_block {
    vec4 factors;  // z: the normal texture's scale (pbr.frag's)
} material;
PACE_TEXTURE(1, 1, 0) uniform sampler2D normal_texture;

layout(location = 0) in vec3 v_normal;
layout(location = 1) in vec4 v_tangent;
layout(location = 2) in vec2 v_uv;
layout(location = 0) out vec4 frag_color;

void main() {
    const vec3 n = pace_mapped_normal(v_normal, v_tangent, texture(normal_texture, v_uv).xyz, material.factors.z);
    frag_color = vec4(fma(n, vec3(0.5), vec3(0.5)), 1.0);
}
