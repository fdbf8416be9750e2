#version 450
#include "pace.glsl"

// Baking an impostor's normal atlas (assets/include/pace/assets/impostor_bake.hpp): the mesh drawn
// with its model-space normals as colour.
layout(location = PACE_POSITION) in vec3 position;
layout(location = PACE_NORMAL) in vec3 normal;
PACE_INSTANCE_TRANSFORM_INPUTS

layout(location = 0) out vec3 v_normal;

void main() {
    v_normal = PACE_INSTANCE_NORMAL(normal);
    gl_Position = pace_clip(PACE_INSTANCE_POINT(vec4(position, 1.0)));
}
