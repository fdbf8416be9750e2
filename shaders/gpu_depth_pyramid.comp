#version 450
// The depth pyramid of occlusion culling (gpu_culling.hpp): level 0 is a pass's depth
// (copy_depth); each dispatch builds the next level, each texel the farthest of the 2x2 texels
// below it, an odd edge's last texel taken once, so that a texel of level k holds the farthest
// depth of the pixels [x * 2^k, (x + 1) * 2^k) x [y * 2^k, (y + 1) * 2^k) of the pass.
#include "pace.glsl"
layout(local_size_x = 8, local_size_y = 8) in;

// The level built: word offsets and sizes of the level below and of this one.
PACE_STORAGE(0) readonly buffer pyramid_level { uint below_at, below_width, below_height, at, width, height; } level;
PACE_STORAGE(1) buffer depth_pyramid { float depths[]; } pyramid;

float below(uint x, uint y) { return pyramid.depths[level.below_at + y * level.below_width + x]; }

void main() {
    const uvec2 p = gl_GlobalInvocationID.xy;
    if (p.x >= level.width || p.y >= level.height) return;
    const uint x0 = 2u * p.x, y0 = 2u * p.y;
    const uint x1 = min(x0 + 1u, level.below_width - 1u), y1 = min(y0 + 1u, level.below_height - 1u);
    pyramid.depths[level.at + p.y * level.width + p.x] = max(max(below(x0, y0), below(x1, y0)), max(below(x0, y1), below(x1, y1)));
}
