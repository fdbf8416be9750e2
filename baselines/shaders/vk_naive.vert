#version 450
// The naive baseline: the view-projection is in a uniform buffer bound once per frame; the
// model matrix and the face colour are pushed before every draw.
layout(location = 0) in vec3 position;
layout(set = 0, binding = 0) uniform frame_block {
    mat4 view_projection;
} frame;
layout(push_constant) uniform draw_constants {
    mat4 model;
    vec4 color;
} pc;

void main() { gl_Position = frame.view_projection * pc.model * vec4(position, 1.0); }
