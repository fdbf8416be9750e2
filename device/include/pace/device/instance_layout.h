// The instance record as the GPU reads it, defined once for C++ (instance_record.hpp) and GLSL
// (shaders/pace.glsl splices this file in): plain #defines, so both languages read them.
//
// One record per drawn instance, 64 bytes (a cache line, and the size of the mat4 a hand-written
// instancing loop uploads): the model matrix's first three rows (the fourth of an affine
// transform is always 0 0 0 1), the tint, four 8-bit unorm channels (r in the lowest byte) that
// multiply the material's colour, then the animation a skinned program plays: one word of clips
// (clip a in bits 0-11, clip b in 12-23, b's blend weight in 24-31 as unorm8) and two floats,
// the clip time at pass time 0 and the playback speed (clip seconds per pass second). The record
// is one vertex-buffer binding, stepped once per instance; each part is a vertex attribute at its
// own location.
#ifndef PACE_INSTANCE_LAYOUT_H
#define PACE_INSTANCE_LAYOUT_H

#define PACE_INSTANCE_BINDING 4  // vertex-buffer binding (GL) / binding number (Vulkan)
#define PACE_INSTANCE_STRIDE 64

#define PACE_INSTANCE_ROW0 4  // locations: rows 0..2 of the model matrix, vec4 each
#define PACE_INSTANCE_ROW1 5
#define PACE_INSTANCE_ROW2 6
#define PACE_INSTANCE_TINT 7  // location of the tint (unorm8x4, read as vec4)
#define PACE_INSTANCE_CLIPS 8  // location of the clip word (uint)
#define PACE_INSTANCE_TIME 9   // location of (start, speed) (vec2)

#define PACE_INSTANCE_ROWS_OFFSET 0
#define PACE_INSTANCE_TINT_OFFSET 48
#define PACE_INSTANCE_CLIPS_OFFSET 52
#define PACE_INSTANCE_TIME_OFFSET 56

#define PACE_MAX_CLIPS 4096  // clips a word can name (12 bits)

#endif
