#version 450
#include "pace.glsl"

// The atlas texel: its albedo times the instance's tint, lit as lambert.frag lights a mesh by
// the texel's model-space normal turned with the instance. Texels the mesh did not cover (alpha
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
layout(location = 2) flat in vec3 v_row0;
layout(location = 3) flat in vec3 v_row1;
layout(location = 4) flat in vec3 v_row2;
layout(location = 0) out vec4 frag_color;

void main() {
    const vec4 albedo = texture(albedo_atlas, v_uv);
    if (albedo.a < 0.5) discard;
    // Both atlases are cleared to zero: at a silhouette the filter blends a texel with that, so
    // each value is divided by the coverage (albedo alpha) to get the mesh's own back.
    const vec4 normal = texture(normal_atlas, v_uv) / albedo.a;
    const vec3 n = fma(normal.xyz, vec3(2.0), vec3(-1.0));
    const vec3 world_normal = vec3(pace_dot3(v_row0, n), pace_dot3(v_row1, n), pace_dot3(v_row2, n));
    float diffuse = max(pace_dot3(pace_normalize(world_normal), material.light_direction.xyz), 0.0);
    float light = fma(1.0 - material.light_direction.w, diffuse, material.light_direction.w);
    const vec4 color = vec4(albedo.rgb / albedo.a, 1.0) * v_tint;
    frag_color = vec4(color.rgb * light, 1.0);
}
