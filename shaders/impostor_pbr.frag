#version 450
#include "pace.glsl"

// The metallic-roughness impostor: the atlas texel's base colour (linear), model-space normal
// and surface (metallic, roughness, occlusion), each divided by the coverage the filter blended
// it with, lit by pace_metallic_roughness as pbr.frag lights the mesh, and sRGB-encoded.
// Texels the mesh did not cover (coverage below one half) are not drawn.
PACE_UBO(1, 0, 1) uniform material_block {
    vec4 light_direction;
    vec4 light_color;
    vec4 sky;
    vec4 ground;
    vec4 atlas;
} material;
PACE_TEXTURE(1, 1, 0) uniform sampler2D albedo_atlas;
PACE_TEXTURE(1, 2, 1) uniform sampler2D normal_atlas;
PACE_TEXTURE(1, 3, 2) uniform sampler2D surface_atlas;

layout(location = 0) in vec2 v_uv;
layout(location = 1) flat in vec4 v_tint;
layout(location = 2) flat in vec3 v_row0;
layout(location = 3) flat in vec3 v_row1;
layout(location = 4) flat in vec3 v_row2;
layout(location = 5) in vec3 v_world;
layout(location = 0) out vec4 frag_color;

void main() {
    const vec4 albedo = texture(albedo_atlas, v_uv);
    if (albedo.a < 0.5) discard;
    const vec4 normal = texture(normal_atlas, v_uv) / albedo.a;
    const vec4 surface = texture(surface_atlas, v_uv) / albedo.a;
    const vec3 m = fma(normal.xyz, vec3(2.0), vec3(-1.0));
    const vec3 n = pace_normalize(vec3(pace_dot3(v_row0, m), pace_dot3(v_row1, m), pace_dot3(v_row2, m)));
    const vec3 v = pace_normalize(pass.camera_position.xyz - v_world);
    const vec3 base = albedo.rgb / albedo.a * v_tint.rgb;
    const vec3 color = pace_metallic_roughness(base, clamp(surface.x, 0.0, 1.0), clamp(surface.y, 0.045, 1.0), clamp(surface.z, 0.0, 1.0), n,
                                               v, material.light_direction, material.light_color.rgb, material.sky.rgb,
                                               material.ground.rgb, vec3(0.0), vec3(0.0));
    frag_color = vec4(pace_encode_srgb(clamp(color, 0.0, 1.0)), 1.0);
}
