#!/usr/bin/env bash
# shader_arithmetic_order.sh SHADER...: fails, naming file and line, where one of Pace's programs
# leaves the order of its arithmetic to the compiler: a dot(), normalize(), length(), distance(),
# cross(), mix(), reflect() or refract() call, or a product with a matrix (`M * v`, `v * M`, for
# the matrices Pace's programs read: the pass's, a material's, a skin). GL compiles the GLSL in
# its driver and Vulkan the SPIR-V glslang makes of it, and the two order and fuse these
# differently (an ulp in a vertex, a flipped depth tie, the last bit of a colour); pace.glsl's
# pace_dot3, pace_dot4, pace_length, pace_normalize, pace_cross and pace_mul fix the order, and
# a product that feeds a sum is written as fma(). pace.glsl itself defines them.
set -u
builtins='\b(dot|normalize|length|distance|cross|mix|reflect|refract)\s*\('
matrices='\b(view_projection|projection|view|light_view_projection|skin)\s*\*|\*\s*(skin|pass\.\w+|material\.\w*(projection|matrix)\w*)\b'
bad=$(grep -nHP "($builtins|$matrices)" "$@" | grep -v '^[^:]*:[0-9]*:\s*//' | grep -v '/pace\.glsl:')
if [ -n "$bad" ]; then
  printf 'arithmetic whose order the compiler chooses (use the pace_ helpers of pace.glsl, fma()):\n%s\n' "$bad"
  exit 1
fi
echo "ok: $# programs fix the order of their arithmetic"
