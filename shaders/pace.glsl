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

// Vertex attribute locations (vertex_semantic) and the instance matrix (locations 4..7).
#define PACE_POSITION 0
#define PACE_NORMAL 1
#define PACE_UV 2
#define PACE_COLOR 3
#define PACE_INSTANCE_MODEL 4

// The pass's camera (core/include/pace/pass_constants.hpp).
PACE_UBO(0, 0, 0) uniform pass_block {
    mat4 view;
    mat4 projection;
    mat4 view_projection;
    vec4 camera_position;
    vec4 viewport;
} pass;
