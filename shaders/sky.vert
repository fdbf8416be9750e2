#version 450
#include "pace.glsl"

// The sky box: a cube around the viewer, drawn with the view's rotation only (the pass sets a
// view without translation), so it never comes nearer. The direction to each point is the
// fragment shader's input. The instance transform is the identity the pass writes.
layout(location = PACE_POSITION) in vec3 position;
PACE_INSTANCE_TRANSFORM_INPUTS

layout(location = 0) out vec3 v_direction;

void main() {
    v_direction = PACE_INSTANCE_POINT(vec4(position, 0.0));
    // Depth w/w = 1, the far plane, whatever the camera's near and far planes.
    gl_Position = pace_clip(v_direction).xyww;
}
