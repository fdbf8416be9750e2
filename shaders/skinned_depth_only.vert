#version 450
#include "pace.glsl"

// depth_only.vert with linear blend skinning first: a skinned mesh's shadow, posed as its
// world pass poses it (the same expression, so the two agree).
layout(location = PACE_POSITION) in vec3 position;
layout(location = PACE_JOINTS) in uvec4 joints;
layout(location = PACE_WEIGHTS) in vec4 weights;
PACE_INSTANCE_TRANSFORM_INPUTS
PACE_INSTANCE_ANIMATION_INPUTS
PACE_TEXTURE(1, 1, 0) uniform sampler2D palette;

void main() {
    const mat3x4 skin = pace_skin_matrix(palette, joints, weights, pace_instance_clips, pace_instance_time);
    gl_Position = pace_clip(PACE_INSTANCE_POINT(vec4(pace_mul(vec4(position, 1.0), skin), 1.0)));
}
