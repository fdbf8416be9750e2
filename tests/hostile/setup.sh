#!/usr/bin/env bash
# setup.sh MAKE_INPUTS PACEMARK DIR: the hostile inputs in DIR, and captures made from a real one:
# its frame 16384x16384, its index and vertex buffers swapped, an attribute past its stride, a
# million empty passes, a 16384x16384 RGBA32F texture.
set -eu
make_inputs=$1 pacemark=$2 dir=$3
rm -rf "$dir"
"$make_inputs" "$dir"
"$pacemark" --backend null --frames 1 --warmup 0 --instances 10 --size 64x48 --capture "$dir/capture" --quiet
for v in big swapped stride passes texture; do cp -r "$dir/capture" "$dir/capture_$v"; done
sed -E -i 's/"width": ?64/"width":16384/; s/"height": ?48/"height":16384/' "$dir/capture_big/capture.json"
sed -E -i 's/"buffer_kind": ?"vertex"/"buffer_kind":"was_vertex"/; s/"buffer_kind": ?"index"/"buffer_kind":"vertex"/; s/"buffer_kind":"was_vertex"/"buffer_kind":"index"/' \
  "$dir/capture_swapped/capture.json"
sed -E -i 's/"float3", ?0, ?0\]/"float3",8,0]/' "$dir/capture_stride/capture.json"
cp "$dir/passes.pace" "$dir/capture_passes/frame.pace"
sed -E -i 's/"resources": ?\[/"resources":[{"kind":"texture","handle":[9,1],"name":"huge","width":16384,"height":16384,"format":"rgba32f","mipmaps":false,"data":[0,0]},/' \
  "$dir/capture_texture/capture.json"
grep -q '"name":"huge"' "$dir/capture_texture/capture.json"
grep -q '"buffer_kind":"index"' "$dir/capture_swapped/capture.json"
grep -q '"float3",8,0\]' "$dir/capture_stride/capture.json"
