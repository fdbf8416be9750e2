#version 450
// The ideal baseline: the instance's model matrix is a per-instance attribute (locations 4..7),
// the view-projection and the face colour are push constants.
layout(location = 0) in vec3 position;
layout(location = 4) in mat4 model;
layout(push_constant) uniform draw_constants {
    mat4 view_projection;
    vec4 color;
} pc;

void main() { gl_Position = pc.view_projection * model * vec4(position, 1.0); }
