// The instance record as the GPU reads it, defined once for C++ (instance_record.hpp) and GLSL
// (shaders/pace.glsl splices this file in): plain #defines, so both languages read them.
//
// One record per drawn instance, 52 bytes: the model matrix's first three rows (the fourth of
// an affine transform is always 0 0 0 1), then the tint, four 8-bit unorm channels (r in the
// lowest byte) that multiply the material's colour. The record is one vertex-buffer binding,
// stepped once per instance; each part is a vertex attribute at its own location.
#ifndef PACE_INSTANCE_LAYOUT_H
#define PACE_INSTANCE_LAYOUT_H

#define PACE_INSTANCE_BINDING 4  // vertex-buffer binding (GL) / binding number (Vulkan)
#define PACE_INSTANCE_STRIDE 52

#define PACE_INSTANCE_ROW0 4  // locations: rows 0..2 of the model matrix, vec4 each
#define PACE_INSTANCE_ROW1 5
#define PACE_INSTANCE_ROW2 6
#define PACE_INSTANCE_TINT 7  // location of the tint (unorm8x4, read as vec4)

#define PACE_INSTANCE_ROWS_OFFSET 0
#define PACE_INSTANCE_TINT_OFFSET 48

#endif
