#version 450
#include "pace.glsl"

// The sky box: a cube around the viewer, drawn with the view's rotation only (the pass sets a
// view without translation), so it never comes nearer. The direction to each point is the
// fragment shader's input. The instance matrix is the identity the pass writes.
layout(location = PACE_POSITION) in vec3 position;
layout(location = PACE_INSTANCE_MODEL) in mat4 model;

layout(location = 0) out vec3 v_direction;

void main() {
    v_direction = (model * vec4(position, 0.0)).xyz;
    // Depth w/w = 1, the far plane, whatever the camera's near and far planes.
    gl_Position = (pass.view_projection * vec4(v_direction, 1.0)).xyww;
}
