#!/usr/bin/env bash
# GL, GL on zink and Vulkan on every Pacemark scene at its defaults: bench/agreement.sh [OUT_DIR]
# (default docs/results). Each scene is drawn on the three in one process (`pacemark --backend
# gl,gl:zink,vk`, frame 0, no warm-up; the orbiting camera's third frame) at 320x180, 640x360 and 1280x720 with
# 3,000, 10,000 and 100,000 agents (boxes in the grid and the showcase), and the pixels that
# differ counted (agreement.csv). Then the conformance suite's table and contact sheet
# (conformance.md, and docs/conformance.png when OUT is docs/results).
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-docs/results}
P=build/bin/pacemark
mkdir -p "$OUT"
CSV=$OUT/agreement.csv

scenes=("pacemark|--scene pacemark"
        "showcase|--scene showcase"
        "crowd|--scene crowd"
        "crowd, bind pose|--scene crowd --animation off"
        "crowd, LOD colours|--scene crowd --lod colors"
        "crowd, GPU-culled|--scene crowd --culling gpu"
        "crowd, 8x8 buildings, occlusion|--scene crowd --buildings 8 --culling gpu --occlusion on"
        "crowd, orbiting, frame 2|--scene crowd --camera orbit --frames 3")
echo "scene,size,agents,pixels differing" > "$CSV"
worst=0
for entry in "${scenes[@]}"; do
  name=${entry%%|*} flags=${entry#*|}
  for size in 320x180 640x360 1280x720; do
    for n in 3000 10000 100000; do
      frames="--frames 1"
      [[ $flags == *--frames* ]] && frames=""
      # shellcheck disable=SC2086
      line=$("$P" --backend gl,gl:zink,vk $flags $frames --warmup 0 --instances "$n" --size "$size" | grep "pixels differing")
      d=$(sed -E 's/.*image: ([0-9]+).*/\1/' <<<"$line")
      echo "agreement: $name, $size, $n: $d pixels differ"
      echo "\"$name\",$size,$n,$d" >> "$CSV"
      [ "$d" -gt "$worst" ] && worst=$d
    done
  done
done
echo "agreement: at most $worst pixels differ ($CSV)"

sheet=$OUT/conformance.png
[ "$(realpath "$OUT")" = "$PWD/docs/results" ] && sheet=docs/conformance.png
build/bin/pace-conformance --markdown --sheet "$sheet" > "$OUT/conformance.md"

# Stamped with the commit and machine, and docs/results.md written again, when OUT is docs/results.
"$(dirname "$0")/../pace.sh" results-doc "$(realpath "$CSV")" "$(realpath "$OUT/conformance.md")"
