#version 450
#include "pace.glsl"

// The atlas texel: its albedo times the instance's tint, lit as lambert.frag lights a mesh by
// the texel's model-space normal. The light comes turned into the instance's frame (v_light,
// per instance), so a fragment takes one dot product with the texel's normal instead of turning
// the normal into the world and normalising it there. Texels the mesh did not cover (alpha
// below one half) are not drawn. The quad keeps its own depth: writing the baked depth per
// texel (gl_FragDepth) was tried and measured worse against the meshes' frame (3.8% of pixels
// off by more than 8/255 at 100k agents, against 3.4%), and it turns early depth tests off.
PACE_UBO(1, 0, 1) uniform material_block {
    vec4 light_direction;  // xyz: towards the light, world space, unit length; w: ambient
    vec4 atlas;            // x: views; y: centre height; z: rows; w: radians between rows
} material;
PACE_TEXTURE(1, 1, 0) uniform sampler2D albedo_atlas;
PACE_TEXTURE(1, 2, 1) uniform sampler2D normal_atlas;

layout(location = 0) in vec2 v_uv;
layout(location = 1) flat in vec4 v_tint;
layout(location = 2) flat in vec3 v_light;  // towards the light in the instance's frame, times 1 - ambient
layout(location = 0) out vec4 frag_color;

void main() {
    const vec4 albedo = texture(albedo_atlas, v_uv);
    if (albedo.a < 0.5) discard;
    // Both atlases are cleared to zero: at a silhouette the filter blends a texel with that, so
    // a texel holds the mesh's value times the coverage (albedo alpha). The normal's encoding
    // n·½+½ times the coverage a, doubled less a, is the normal times a: the direction Lambert
    // needs, with the length folded into the one inverse square root.
    const vec3 n = fma(texture(normal_atlas, v_uv).xyz, vec3(2.0), -vec3(albedo.a));
    const float diffuse = max(pace_dot3(n, v_light), 0.0) * inversesqrt(max(pace_dot3(n, n), 1e-12));
    const float light = diffuse + material.light_direction.w;
    frag_color = vec4(albedo.rgb * v_tint.rgb * (light / albedo.a), 1.0);
}
