#version 450
#include "pace.glsl"

// An impostor (assets/include/pace/assets/impostor_bake.hpp): a quad that faces the camera, turning
// about the instance's vertical axis and tilting up to it, showing the atlas view baked from
// the direction nearest the camera's as seen from the instance (views evenly around +Y, view 0
// from the front, +Z; rows of elevations above the horizon). The quad's corners are in the
// mesh's units about the middle of its height: x across the view, y up it.
layout(location = PACE_POSITION) in vec3 position;
layout(location = PACE_UV) in vec2 uv;
PACE_INSTANCE_TRANSFORM_INPUTS
PACE_INSTANCE_TINT_INPUT

PACE_UBO(1, 0, 1) uniform material_block {
    vec4 light_direction;  // xyz: towards the light, world space, unit length; w: ambient
    vec4 atlas;            // x: views, side by side; y: the quad's centre height; z: rows of
                           // elevations, one above the other; w: radians between rows
} material;

layout(location = 0) out vec2 v_uv;
layout(location = 1) flat out vec4 v_tint;
layout(location = 2) flat out vec3 v_row0;  // the instance's rotation (rows), for the normals
layout(location = 3) flat out vec3 v_row1;
layout(location = 4) flat out vec3 v_row2;

void main() {
    const pace_impostor at = pace_impostor_place(position, uv, material.atlas, pace_instance_row0, pace_instance_row1, pace_instance_row2);
    v_uv = at.uv;
    v_tint = pace_instance_tint;
    v_row0 = pace_instance_row0.xyz / at.scale;
    v_row1 = pace_instance_row1.xyz / at.scale;
    v_row2 = pace_instance_row2.xyz / at.scale;
    gl_Position = pace_clip(at.world);
}
