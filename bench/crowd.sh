#!/usr/bin/env bash
# The crowd scene's figures (docs/guide.md, "Crowds"): bench/crowd.sh [OUT_DIR] (default docs/results).
#  - 10k, 100k and 1M agents on null, gl and vk, LOD on and off: frame time, every stage and the
#    triangles drawn (crowd-BACKEND-N[-lodoff].json). A GL or Vulkan frame of 1M full figures is
#    1.8G triangles (minutes on llvmpipe), so LOD off runs there up to 100k;
#  - the pixels LOD changes at 100k: the same frozen frame with LOD on and off, compared at a
#    tolerance of 8/255 (crowd-100k-pixels.json, and both images);
#  - the update stage at 1M on one and two threads, and a moving frame against a standing
#    one, on null: eight interleaved runs each, warmed up past the instance buffer's six
#    regions so that no measured frame first-touches its pages (crowd-update.csv).
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-docs/results}
P=build/bin/pacemark
C=build/bin/pace-compare
mkdir -p "$OUT"

for b in null gl vk; do
  for n in 10000 100000 1000000; do
    frames=20
    [ "$b" != null ] && [ "$n" -ge 1000000 ] && frames=5
    echo "crowd: $b, $n agents, LOD on"
    "$P" --backend "$b" --scene crowd --instances "$n" --frames "$frames" --warmup 2 --quiet \
      --report "$OUT/crowd-$b-$n.json"
    if [ "$b" = null ] || [ "$n" -le 100000 ]; then
      off_frames=$frames
      [ "$b" != null ] && off_frames=$(( n >= 100000 ? 2 : 5 ))
      echo "crowd: $b, $n agents, LOD off"
      "$P" --backend "$b" --scene crowd --instances "$n" --frames "$off_frames" --warmup 1 --lod off --quiet \
        --report "$OUT/crowd-$b-$n-lodoff.json"
    fi
  done
done

echo "crowd: the pixels LOD changes at 100k agents (gl)"
"$P" --backend gl --scene crowd --instances 100000 --frames 1 --warmup 0 --freeze --quiet --out "$OUT/crowd-100k-lod.png"
"$P" --backend gl --scene crowd --instances 100000 --frames 1 --warmup 0 --freeze --quiet --lod off \
  --out "$OUT/crowd-100k-lodoff.png"
"$C" "$OUT/crowd-100k-lod.png" "$OUT/crowd-100k-lodoff.png" --tolerance 8 --json > "$OUT/crowd-100k-pixels.json" || true

echo "crowd: update and frame at 1M agents on null, moving and standing, 1 and 2 threads"
echo "run,threads,crowd,frame_ms,update_ms" > "$OUT/crowd-update.csv"
for run in 1 2 3 4 5 6 7 8; do
  for t in 1 2; do
    for mode in moving standing; do
      flag=()
      [ "$mode" = standing ] && flag=(--freeze)
      "$P" --backend null --scene crowd --instances 1000000 --threads "$t" --frames 30 --warmup 6 --quiet \
        --report "$OUT/crowd-update-run.json" "${flag[@]}"
      python3 - "$OUT/crowd-update-run.json" "$run" "$t" "$mode" >> "$OUT/crowd-update.csv" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print(f"{sys.argv[2]},{sys.argv[3]},{sys.argv[4]},{r['frame_ms']['median']:.3f},{r['stages_ms']['update']:.3f}")
PY
    done
  done
done
rm -f "$OUT/crowd-update-run.json"
echo "crowd: $OUT/crowd-*.json, $OUT/crowd-update.csv, $OUT/crowd-100k-pixels.json"
