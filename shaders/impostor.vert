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
layout(location = 2) flat out vec3 v_light;  // towards the light in the instance's frame, times 1 - ambient

void main() {
    const pace_impostor at = pace_impostor_place(position, uv, material.atlas, pace_instance_row0, pace_instance_row1, pace_instance_row2);
    v_uv = at.uv;
    v_tint = pace_instance_tint;
    // The rows are the rotation times the scale: the light through their transpose, over the
    // scale, is the light in the instance's frame (what the world normal's dot product with it
    // was, taken on the texel's own normal).
    const vec3 l = material.light_direction.xyz;
    const vec3 turned = fma(pace_instance_row2.xyz, vec3(l.z), fma(pace_instance_row1.xyz, vec3(l.y), pace_instance_row0.xyz * l.x));
    v_light = turned * ((1.0 - material.light_direction.w) / at.scale);
    gl_Position = pace_clip(at.world);
}
