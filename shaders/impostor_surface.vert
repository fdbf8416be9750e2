#version 450
#include "pace.glsl"

// The impostor bake's surface atlas (impostor_surface.frag): the mesh's texture coordinates.
layout(location = PACE_POSITION) in vec3 position;
layout(location = PACE_UV) in vec2 uv;
PACE_INSTANCE_TRANSFORM_INPUTS

layout(location = 0) out vec2 v_uv;

void main() {
    v_uv = uv;
    gl_Position = pace_clip(PACE_INSTANCE_POINT(vec4(position, 1.0)));
}
