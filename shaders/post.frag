#version 450
#include "pace.glsl"

// The post-process pass (core/include/pace/post_process_pass.hpp): a glow, then a tone map.
// Glow: the parts of the source brighter than a threshold, blurred by a 5x5 binomial kernel
// whose taps are `step` texels apart, added back. Tone map: an exponential curve scaled so that
// 0 stays 0 and 1 stays 1, lifting the mid-tones by the exposure and rolling off what the glow
// pushed past white. Texels are read with texelFetch, so no backend's filtering enters.
PACE_UBO(1, 0, 1) uniform material_block {
    vec4 settings;  // x: exposure, y: glow strength, z: glow threshold, w: glow tap step in texels
    vec4 mode;      // x: 1 applies the effect, 0 copies the source as it is (the pass turned off)
} material;
PACE_TEXTURE(1, 1, 0) uniform sampler2D source;

layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 frag_color;

void main() {
    const ivec2 size = textureSize(source, 0);
    const ivec2 at = clamp(ivec2(floor(v_uv * vec2(size))), ivec2(0), size - 1);
    const vec3 base = texelFetch(source, at, 0).rgb;
    if (material.mode.x == 0.0) {
        frag_color = vec4(base, 1.0);
        return;
    }
    const float weights[5] = float[5](1.0, 4.0, 6.0, 4.0, 1.0);
    const int step = max(int(material.settings.w), 1);
    vec3 glow = vec3(0.0);
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 5; ++i) {
            const ivec2 t = clamp(at + ivec2(i - 2, j - 2) * step, ivec2(0), size - 1);
            glow = fma(vec3(weights[i] * weights[j]), max(texelFetch(source, t, 0).rgb - material.settings.z, vec3(0.0)), glow);
        }
    const vec3 c = fma(vec3(material.settings.y / 256.0), glow, base);
    const float e = material.settings.x;
    frag_color = vec4((1.0 - exp(-c * e)) / (1.0 - exp(-e)), 1.0);
}
