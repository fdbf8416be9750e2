#version 450
#include "pace.glsl"

// The material colour times its base texture (a white texel when it has none), lit by Lambert
// diffuse under one directional light and an ambient term, and the light's shadow map
// (core/include/pace/shadow_map_pass.hpp) with percentage-closer filtering: each of the
// 3x3 texels around the point votes lit or shadowed by its own depth test, and the votes are
// averaged. texelFetch reads depths exactly, so no backend's filtering enters the test.
//
// The filter's radius is a constant of the program, not a material constant. lavapipe (Mesa
// 22.3) compiles a loop bounded by a uniform again, with the value inlined, each time the
// material's block is bound, and keeps every such variant: the showcase grew by about 15 MiB
// and spent about 60 ms of compiling a frame.
const int pcf_radius = 1;
PACE_UBO(1, 0, 1) uniform material_block {
    vec4 color;
    vec4 light_direction;       // xyz: towards the light, world space, unit length; w: ambient
    mat4 light_view_projection; // world to the shadow map's clip space (depth 0..1)
    vec4 shadow;                // x: depth bias; yzw: zero
} material;
PACE_TEXTURE(1, 1, 0) uniform sampler2D shadow_map;
PACE_TEXTURE(1, 2, 1) uniform sampler2D base_texture;

layout(location = 0) in vec3 v_normal;
layout(location = 1) in vec3 v_world;
layout(location = 2) in vec2 v_uv;
layout(location = 3) flat in vec4 v_tint;
layout(location = 0) out vec4 frag_color;

float lit_fraction() {
    const vec4 clip = pace_mul(material.light_view_projection, vec4(v_world, 1.0));
    const vec3 p = clip.xyz / clip.w;
    // Row 0 of the map is clip-space y = -1 on every backend (Pace's memory order).
    const vec2 uv = fma(p.xy, vec2(0.5), vec2(0.5));
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))) || p.z > 1.0) return 1.0;
    const ivec2 size = textureSize(shadow_map, 0);
    const ivec2 centre = ivec2(floor(uv * vec2(size)));
    float lit = 0.0;
    for (int dy = -pcf_radius; dy <= pcf_radius; ++dy)
        for (int dx = -pcf_radius; dx <= pcf_radius; ++dx) {
            const ivec2 t = clamp(centre + ivec2(dx, dy), ivec2(0), size - 1);
            lit += p.z - material.shadow.x <= texelFetch(shadow_map, t, 0).r ? 1.0 : 0.0;
        }
    return lit / float((2 * pcf_radius + 1) * (2 * pcf_radius + 1));
}

void main() {
    const float diffuse = max(pace_dot3(pace_normalize(v_normal), material.light_direction.xyz), 0.0);
    const float ambient = material.light_direction.w;
    const float light = fma(1.0 - ambient, diffuse * lit_fraction(), ambient);
    const vec4 base = material.color * v_tint * texture(base_texture, v_uv);
    frag_color = vec4(base.rgb * light, base.a);
}
