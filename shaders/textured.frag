#version 450
#include "pace.glsl"

// The material colour times the instance's tint and its texture. Texture row 0 (the first row uploaded) is at v = 0.
PACE_UBO(1, 0, 1) uniform material_block {
    vec4 color;
} material;
PACE_TEXTURE(1, 1, 0) uniform sampler2D base_texture;

layout(location = 0) in vec2 v_uv;
layout(location = 1) flat in vec4 v_tint;
layout(location = 0) out vec4 frag_color;

void main() {
    frag_color = material.color * v_tint * texture(base_texture, v_uv);
}
