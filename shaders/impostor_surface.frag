#version 450
#include "pace.glsl"

// The impostor bake's surface atlas: a metallic-roughness material's metallic, roughness and
// occlusion (the factors times their textures, as pbr.frag reads them), coverage 1.
PACE_UBO(1, 0, 1) uniform material_block {
    vec4 factors;  // x: metallic, y: roughness, z: unused, w: occlusion strength (pbr.frag's)
} material;
PACE_TEXTURE(1, 1, 0) uniform sampler2D metallic_roughness_texture;
PACE_TEXTURE(1, 2, 1) uniform sampler2D occlusion_texture;

layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 frag_color;

void main() {
    const vec4 mr = texture(metallic_roughness_texture, v_uv);
    const float occlusion = fma(material.factors.w, texture(occlusion_texture, v_uv).r - 1.0, 1.0);
    frag_color = vec4(material.factors.x * mr.b, material.factors.y * mr.g, occlusion, 1.0);
}
