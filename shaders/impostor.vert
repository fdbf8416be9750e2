#version 450
#include "pace.glsl"

// An impostor (assets/include/pace/impostor_bake.hpp): a quad that turns about the vertical
// axis to face the camera, showing the atlas view baked from the direction nearest the
// camera's, as seen from the instance (views evenly around +Y, view 0 from the front, +Z).
// The quad's corners are in the mesh's units: x across the view, y up.
layout(location = PACE_POSITION) in vec3 position;
layout(location = PACE_UV) in vec2 uv;
PACE_INSTANCE_TRANSFORM_INPUTS
PACE_INSTANCE_TINT_INPUT

PACE_UBO(1, 0, 1) uniform material_block {
    vec4 light_direction;  // xyz: towards the light, world space, unit length; w: ambient
    vec4 atlas;            // x: views in the atlas, side by side
} material;

layout(location = 0) out vec2 v_uv;
layout(location = 1) flat out vec4 v_tint;
layout(location = 2) flat out vec3 v_row0;  // the instance's rotation (rows), for the normals
layout(location = 3) flat out vec3 v_row1;
layout(location = 4) flat out vec3 v_row2;

void main() {
    const vec3 origin = vec3(pace_instance_row0.w, pace_instance_row1.w, pace_instance_row2.w);
    const vec3 column0 = vec3(pace_instance_row0.x, pace_instance_row1.x, pace_instance_row2.x);
    const float scale = length(column0);
    const vec3 to_eye = pass.camera_position.xyz - origin;
    // The view: the direction to the eye in the instance's own frame, as an angle about +Y.
    const vec3 local = vec3(dot(vec3(pace_instance_row0.x, pace_instance_row1.x, pace_instance_row2.x), to_eye),
                            dot(vec3(pace_instance_row0.y, pace_instance_row1.y, pace_instance_row2.y), to_eye),
                            dot(vec3(pace_instance_row0.z, pace_instance_row1.z, pace_instance_row2.z), to_eye));
    const float views = material.atlas.x;
    const float step = 6.28318530718 / views;
    const float view = mod(floor(atan(local.x, local.z) / step + 0.5) + views, views);
    // Facing the eye about the vertical axis (a camera straight above keeps the last
    // horizontal direction of +Z).
    const vec2 flat_dir = to_eye.xz;
    const vec3 towards = dot(flat_dir, flat_dir) > 1e-12 ? normalize(vec3(flat_dir.x, 0.0, flat_dir.y)) : vec3(0, 0, 1);
    const vec3 right = cross(vec3(0.0, 1.0, 0.0), towards);
    const vec3 world = origin + (right * position.x + vec3(0.0, position.y, 0.0)) * scale;
    v_uv = vec2((view + uv.x) / views, uv.y);
    v_tint = pace_instance_tint;
    v_row0 = pace_instance_row0.xyz / scale;
    v_row1 = pace_instance_row1.xyz / scale;
    v_row2 = pace_instance_row2.xyz / scale;
    gl_Position = pass.view_projection * vec4(world, 1.0);
}
