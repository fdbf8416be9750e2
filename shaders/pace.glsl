// Declarations shared by every Pace program. The build splices this file in place of
// `#include "pace.glsl"` (with #line directives, so messages keep each file's own lines).
// Vulkan has descriptor sets; GL has one namespace of binding points: the macros map
// (set, binding) to the GL binding, so one source serves both APIs.
#ifdef VULKAN
#define PACE_UBO(set_, binding_, gl_binding_) layout(std140, set = set_, binding = binding_)
#define PACE_TEXTURE(set_, binding_, gl_unit_) layout(set = set_, binding = binding_)
#else
#define PACE_UBO(set_, binding_, gl_binding_) layout(std140, binding = gl_binding_)
#define PACE_TEXTURE(set_, binding_, gl_unit_) layout(binding = gl_unit_)
#endif

// Vertex attribute locations (vertex_semantic).
#define PACE_POSITION 0
#define PACE_NORMAL 1
#define PACE_UV 2
#define PACE_COLOR 3

// The instance record (core/include/pace/instance_layout.h, spliced in by the build): a vertex
// shader declares the parts it reads with these macros, as its pipeline's instance_inputs do.
#include "instance_layout.h"
#define PACE_INSTANCE_TRANSFORM_INPUTS                                    \
    layout(location = PACE_INSTANCE_ROW0) in vec4 pace_instance_row0; \
    layout(location = PACE_INSTANCE_ROW1) in vec4 pace_instance_row1; \
    layout(location = PACE_INSTANCE_ROW2) in vec4 pace_instance_row2;
#define PACE_INSTANCE_TINT_INPUT layout(location = PACE_INSTANCE_TINT) in vec4 pace_instance_tint;
// The model matrix applied to a point (w = 1) or a direction (w = 0), and its linear part to a
// normal (instances carry rotations, translations and uniform scales, so normals stay
// perpendicular; the fragment shader renormalizes). Every program that places geometry uses
// PACE_INSTANCE_POINT, so two material passes at equal depth meet exactly the same depths.
#define PACE_INSTANCE_POINT(p) \
    vec3(dot(pace_instance_row0, (p)), dot(pace_instance_row1, (p)), dot(pace_instance_row2, (p)))
#define PACE_INSTANCE_NORMAL(n) \
    vec3(dot(pace_instance_row0.xyz, (n)), dot(pace_instance_row1.xyz, (n)), dot(pace_instance_row2.xyz, (n)))

// The pass's camera (core/include/pace/pass_constants.hpp).
PACE_UBO(0, 0, 0) uniform pass_block {
    mat4 view;
    mat4 projection;
    mat4 view_projection;
    vec4 camera_position;
    vec4 viewport;
    vec4 time;  // x: seconds, the clock animations play by
} pass;
