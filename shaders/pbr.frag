#version 450
#include "pace.glsl"

// glTF 2.0's metallic-roughness material (the specification's appendix B): GGX distribution,
// Smith height-correlated visibility, Schlick Fresnel and Lambert diffuse, under one sun and a
// hemisphere ambient (sky above, ground below, mixed by the normal's height), with normal,
// occlusion and emissive textures. Colours are computed linear and written sRGB-encoded for an
// 8-bit target. The ambient term lights the diffuse colour plus the specular colour at normal
// incidence (f0) by the hemisphere, times the occlusion; the emissive adds on top.
//
// Alpha: opaque writes 1; mask discards below the cutoff, then writes 1; blend writes it.
// Double-sided materials light a back face with its normal (and tangent frame) flipped.
// Perceptual roughness is kept at 0.045 or more, so a mirror's highlight stays finite.
PACE_UBO(1, 0, 1) uniform material_block {
    vec4 base_color;       // baseColorFactor (linear), times the instance's tint
    vec4 factors;          // x: metallic, y: roughness, z: normal scale, w: occlusion strength
    vec4 emissive;         // rgb: emissive factor x strength (linear); w: alpha cutoff
    vec4 light_direction;  // xyz: towards the sun, world space, unit length; w: sun intensity
    vec4 light_color;      // rgb: the sun's colour; w: alpha mode (0 opaque, 1 mask, 2 blend)
    vec4 sky;              // rgb: the hemisphere's light from above; w: 1 double-sided, 0 not
    vec4 ground;           // rgb: its light from below; w: zero
} material;
PACE_TEXTURE(1, 1, 0) uniform sampler2D base_color_texture;  // sRGB
PACE_TEXTURE(1, 2, 1) uniform sampler2D metallic_roughness_texture;
PACE_TEXTURE(1, 3, 2) uniform sampler2D normal_texture;
PACE_TEXTURE(1, 4, 3) uniform sampler2D occlusion_texture;
PACE_TEXTURE(1, 5, 4) uniform sampler2D emissive_texture;  // sRGB

layout(location = 0) in vec3 v_world;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec4 v_tangent;
layout(location = 3) in vec2 v_uv;
layout(location = 4) flat in vec4 v_tint;
layout(location = 0) out vec4 frag_color;

void main() {
    vec4 base = material.base_color * v_tint * texture(base_color_texture, v_uv);
    const float mode = material.light_color.w;
    if (mode == 1.0 && base.a < material.emissive.w) discard;
    if (mode != 2.0) base.a = 1.0;

    const vec4 mr = texture(metallic_roughness_texture, v_uv);
    const float metallic = clamp(material.factors.x * mr.b, 0.0, 1.0);
    const float roughness = clamp(material.factors.y * mr.g, 0.045, 1.0);

    // The shading normal: the interpolated frame (MikkTSpace's per-pixel convention: the
    // bitangent from the unnormalized normal and tangent), the texture's normal in it.
    const float side = material.sky.w == 1.0 && !gl_FrontFacing ? -1.0 : 1.0;
    const vec3 n = pace_mapped_normal(v_normal * side, vec4(v_tangent.xyz * side, v_tangent.w), texture(normal_texture, v_uv).xyz,
                                      material.factors.z);

    const vec3 v = pace_normalize(pass.camera_position.xyz - v_world);
    const float occlusion = fma(material.factors.w, texture(occlusion_texture, v_uv).r - 1.0, 1.0);
    const vec3 emitted_by = texture(emissive_texture, v_uv).rgb;
    const vec3 color = pace_metallic_roughness(base.rgb, metallic, roughness, occlusion, n, v, material.light_direction,
                                               material.light_color.rgb, material.sky.rgb, material.ground.rgb,
                                               material.emissive.rgb, emitted_by);
    frag_color = vec4(pace_encode_srgb(clamp(color, 0.0, 1.0)), base.a);
}
