#version 450
#include "pace.glsl"

// The composite pass (passes/include/pace/passes/composite_pass.hpp): one layer's colour and its depth,
// texel for texel. The depth is written as the fragment's, so the depth test (less, in layer
// order) keeps the nearest layer per pixel and the first on a tie; a tile writes depth 0 over
// the cleared 1.
PACE_UBO(1, 0, 1) uniform material_block {
    vec4 mode;  // x: 1 writes the layer's depth, 0 writes 0 (a tile)
} material;
PACE_TEXTURE(1, 1, 0) uniform sampler2D layer_color;
PACE_TEXTURE(1, 2, 1) uniform sampler2D layer_depth;

layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 frag_color;

void main() {
    const ivec2 size = textureSize(layer_color, 0);
    const ivec2 at = clamp(ivec2(floor(v_uv * vec2(size))), ivec2(0), size - 1);
    frag_color = texelFetch(layer_color, at, 0);
    gl_FragDepth = material.mode.x != 0.0 ? texelFetch(layer_depth, at, 0).r : 0.0;
}
