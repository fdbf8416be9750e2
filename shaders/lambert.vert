#version 450
#include "pace.glsl"

layout(location = PACE_POSITION) in vec3 position;
layout(location = PACE_NORMAL) in vec3 normal;
layout(location = PACE_INSTANCE_MODEL) in mat4 model;

layout(location = 0) out vec3 v_normal;

void main() {
    // Instances carry rotations, translations and uniform scales: mat3(model) keeps normals
    // perpendicular, and the fragment shader renormalizes.
    v_normal = mat3(model) * normal;
    gl_Position = pass.view_projection * model * vec4(position, 1.0);
}
