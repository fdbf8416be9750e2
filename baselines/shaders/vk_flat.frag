#version 450
// Both baselines push the face colour at byte 64.
layout(push_constant) uniform draw_constants {
    layout(offset = 64) vec4 color;
} pc;
layout(location = 0) out vec4 frag_color;

void main() { frag_color = pc.color; }
