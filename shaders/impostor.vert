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
    const vec3 origin = vec3(pace_instance_row0.w, pace_instance_row1.w, pace_instance_row2.w);
    const vec3 column0 = vec3(pace_instance_row0.x, pace_instance_row1.x, pace_instance_row2.x);
    const vec3 column1 = vec3(pace_instance_row0.y, pace_instance_row1.y, pace_instance_row2.y);
    const vec3 column2 = vec3(pace_instance_row0.z, pace_instance_row1.z, pace_instance_row2.z);
    const float scale = pace_length(column0);
    const vec3 up = column1 / scale;  // the instance's vertical axis
    const vec3 centre = fma(column1, vec3(material.atlas.y), origin);
    const vec3 to_eye = pass.camera_position.xyz - centre;
    // The view: the direction to the eye in the instance's own frame, as an angle about +Y and
    // an elevation above its horizon.
    const vec3 local = vec3(pace_dot3(column0, to_eye), pace_dot3(column1, to_eye), pace_dot3(column2, to_eye));
    const float views = material.atlas.x;
    const float step = 6.28318530718 / views;
    const float view = mod(floor(atan(local.x, local.z) / step + 0.5) + views, views);
    const float elevation = atan(local.y, sqrt(fma(local.z, local.z, local.x * local.x)));
    const float row = clamp(floor(elevation / max(material.atlas.w, 1e-6) + 0.5), 0.0, material.atlas.z - 1.0);
    // Facing the eye about the axis, tilted up to the row's elevation (the view's, not the
    // eye's: the quad stands as the baked view's camera saw it): across, perpendicular to the
    // axis and the direction to the eye (an eye straight above keeps the instance's own +X).
    vec3 right = pace_cross(up, to_eye);
    right = pace_dot3(right, right) > 1e-12 ? pace_normalize(right) : pace_normalize(column0);
    const vec3 towards = pace_cross(right, up);  // horizontal, towards the eye
    const float tilt = row * material.atlas.w;
    const vec3 view_up = fma(up, vec3(cos(tilt)), -(towards * sin(tilt)));
    const vec3 world = fma(fma(right, vec3(position.x), view_up * position.y), vec3(scale), centre);
    v_uv = vec2((view + uv.x) / views, (row + uv.y) / material.atlas.z);
    v_tint = pace_instance_tint;
    v_row0 = pace_instance_row0.xyz / scale;
    v_row1 = pace_instance_row1.xyz / scale;
    v_row2 = pace_instance_row2.xyz / scale;
    gl_Position = pace_clip(world);
}
