#!/usr/bin/env bash
# make_corpus.sh OUT GLTFPACK GLTF_TRANSFORM WALKER.gltf QUAD.obj: the content corpus, made by the
# packers people use from Pace's own assets. The walker (skinned, two clips): itself, a .glb
# copy, glTF-Transform's quantize, meshopt and resample, gltfpack's default, -cc and -noq. The
# textured quad (an OBJ with an MTL and a PNG): gltfpack's default, -cc and -noq, and
# glTF-Transform's quantize and meshopt of the -noq file. Thirteen files; each line of
# OUT/corpus.txt is FILE ORIGINAL SCENE (the original each is compared with, and the scene that
# draws it).
set -euo pipefail
out=$1 gltfpack=$2 transform=$3 walker=$4 quad=$5
mkdir -p "$out"
cd "$out"
run() { "$@" > /dev/null 2>&1 || { echo "make_corpus: failed: $*" >&2; "$@"; exit 1; }; }
cp "$walker" walker.gltf
cp "$(dirname "$quad")"/checker4.png "$(dirname "$quad")"/textured_quad.mtl "$quad" .
run "$transform" copy walker.gltf walker.glb
run "$transform" quantize walker.gltf walker-quantize.glb
run "$transform" meshopt walker.gltf walker-meshopt.glb
run "$transform" resample walker.gltf walker-resample.glb
run "$gltfpack" -i walker.gltf -o walker-gltfpack.glb
run "$gltfpack" -i walker.gltf -o walker-gltfpack-cc.glb -cc
run "$gltfpack" -i walker.gltf -o walker-gltfpack-noq.glb -noq
run "$gltfpack" -i textured_quad.obj -o quad-gltfpack.glb
run "$gltfpack" -i textured_quad.obj -o quad-gltfpack-cc.glb -cc
run "$gltfpack" -i textured_quad.obj -o quad-gltfpack-noq.glb -noq
run "$transform" quantize quad-gltfpack-noq.glb quad-quantize.glb
run "$transform" meshopt quad-gltfpack-noq.glb quad-meshopt.glb
{
  for f in walker.gltf walker.glb walker-quantize.glb walker-meshopt.glb walker-resample.glb walker-gltfpack.glb \
           walker-gltfpack-cc.glb walker-gltfpack-noq.glb; do
    echo "$f walker.gltf crowd"
  done
  for f in quad-gltfpack.glb quad-gltfpack-cc.glb quad-gltfpack-noq.glb quad-quantize.glb quad-meshopt.glb; do
    echo "$f textured_quad.obj showcase"
  done
} > corpus.txt
echo "make_corpus: $(wc -l < corpus.txt) files in $out"
