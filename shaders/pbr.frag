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

const float pi = 3.14159265358979;

// The sRGB transfer function, linear to encoded.
vec3 pace_encode_srgb(vec3 c) {
    const vec3 lo = c * 12.92;
    const vec3 hi = fma(pow(c, vec3(1.0 / 2.4)), vec3(1.055), vec3(-0.055));
    return vec3(c.r <= 0.0031308 ? lo.r : hi.r, c.g <= 0.0031308 ? lo.g : hi.g, c.b <= 0.0031308 ? lo.b : hi.b);
}

void main() {
    vec4 base = material.base_color * v_tint * texture(base_color_texture, v_uv);
    const float mode = material.light_color.w;
    if (mode == 1.0 && base.a < material.emissive.w) discard;
    if (mode != 2.0) base.a = 1.0;

    const vec4 mr = texture(metallic_roughness_texture, v_uv);
    const float metallic = clamp(material.factors.x * mr.b, 0.0, 1.0);
    const float roughness = clamp(material.factors.y * mr.g, 0.045, 1.0);
    const float alpha = roughness * roughness, alpha2 = alpha * alpha;

    // The shading normal: the interpolated frame (MikkTSpace's per-pixel convention: the
    // bitangent from the unnormalized normal and tangent), the texture's normal in it.
    const float side = material.sky.w == 1.0 && !gl_FrontFacing ? -1.0 : 1.0;
    const vec3 vn = v_normal * side, vt = v_tangent.xyz * side;
    const vec3 vb = pace_cross(vn, vt) * v_tangent.w;
    vec3 t = fma(texture(normal_texture, v_uv).xyz, vec3(2.0), vec3(-1.0));
    t.xy *= material.factors.z;
    const vec3 n = pace_normalize(fma(vec3(t.z), vn, fma(vec3(t.y), vb, t.x * vt)));

    const vec3 v = pace_normalize(pass.camera_position.xyz - v_world);
    const vec3 l = material.light_direction.xyz;
    const vec3 h = pace_normalize(l + v);
    const float n_l = clamp(pace_dot3(n, l), 0.0, 1.0);
    const float n_v = clamp(pace_dot3(n, v), 1e-4, 1.0);
    const float n_h = clamp(pace_dot3(n, h), 0.0, 1.0);
    const float v_h = clamp(pace_dot3(v, h), 0.0, 1.0);

    const vec3 c_diff = base.rgb * (1.0 - metallic);
    const vec3 f0 = fma(base.rgb - vec3(0.04), vec3(metallic), vec3(0.04));
    const float schlick = pow(1.0 - v_h, 5.0);
    const vec3 fresnel = fma(vec3(1.0) - f0, vec3(schlick), f0);
    const float d_root = fma(n_h * n_h, alpha2 - 1.0, 1.0);
    const float distribution = alpha2 / (pi * d_root * d_root);
    const float vis_l = n_l + sqrt(fma(1.0 - alpha2, n_l * n_l, alpha2));
    const float vis_v = n_v + sqrt(fma(1.0 - alpha2, n_v * n_v, alpha2));
    const float visibility = 1.0 / (vis_l * vis_v);
    // Every product that feeds a sum is an fma: the two APIs' compilers would fuse it differently.
    const vec3 diffuse = (vec3(1.0) - fresnel) * c_diff * (1.0 / pi);
    const vec3 brdf = fma(fresnel, vec3(distribution * visibility), diffuse);
    const vec3 sun = material.light_color.rgb * (material.light_direction.w * n_l);

    const float occlusion = fma(material.factors.w, texture(occlusion_texture, v_uv).r - 1.0, 1.0);
    const vec3 hemisphere = fma(material.sky.rgb - material.ground.rgb, vec3(fma(n.y, 0.5, 0.5)), material.ground.rgb);
    const vec3 ambient = hemisphere * fma(base.rgb, vec3(1.0 - metallic), f0) * occlusion;
    const vec3 lit = fma(material.emissive.rgb, texture(emissive_texture, v_uv).rgb, ambient);
    const vec3 color = fma(brdf, sun, lit);
    frag_color = vec4(pace_encode_srgb(clamp(color, 0.0, 1.0)), base.a);
}
