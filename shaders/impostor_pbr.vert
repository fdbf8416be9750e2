#version 450
#include "pace.glsl"

// The metallic-roughness impostor (impostor_pbr.frag): placed as impostor.vert places it
// (pace_impostor_place), with the corner's world position for the view direction.
layout(location = PACE_POSITION) in vec3 position;
layout(location = PACE_UV) in vec2 uv;
PACE_INSTANCE_TRANSFORM_INPUTS
PACE_INSTANCE_TINT_INPUT

PACE_UBO(1, 0, 1) uniform material_block {
    vec4 light_direction;  // xyz: towards the sun, unit; w: its intensity
    vec4 light_color;      // rgb: the sun's colour
    vec4 sky;              // rgb: the hemisphere's light from above
    vec4 ground;           // rgb: from below
    vec4 atlas;            // x: views; y: centre height; z: rows; w: radians between rows
} material;

layout(location = 0) out vec2 v_uv;
layout(location = 1) flat out vec4 v_tint;
layout(location = 2) flat out vec3 v_row0;
layout(location = 3) flat out vec3 v_row1;
layout(location = 4) flat out vec3 v_row2;
layout(location = 5) out vec3 v_world;

void main() {
    const pace_impostor at = pace_impostor_place(position, uv, material.atlas, pace_instance_row0, pace_instance_row1, pace_instance_row2);
    v_uv = at.uv;
    v_tint = pace_instance_tint;
    v_row0 = pace_instance_row0.xyz / at.scale;
    v_row1 = pace_instance_row1.xyz / at.scale;
    v_row2 = pace_instance_row2.xyz / at.scale;
    v_world = at.world;
    gl_Position = pace_clip(at.world);
}
