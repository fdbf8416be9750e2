#!/usr/bin/env bash
# GPU and occlusion culling against CPU culling (docs/findings.md, "GPU culling"): bench/occlusion.sh [OUT_DIR]
# (default docs/results). For the crowd scene among buildings (--buildings 4, walking) and the
# Pacemark grid, at 100,000 and 1,000,000 instances, on gl and vk: --culling cpu, --culling gpu
# and --culling gpu --occlusion on, one after the other in one run; per run the median frame,
# Pace's own CPU stages (cull + key + sort + encode), the application's update (the crowd's walk:
# in place under CPU culling, written whole into the device's region under GPU culling), the
# instances drawn and hidden, and whether the last frame's image equals the CPU-culled one
# (pace-compare). Writes occlusion.csv there and prints it as a Markdown table. The counts of GPU-culled instances are read frame_latency() + 1
# frames late; the warm-up lets them come from a frame that hides (occlusion culling hides from
# its third frame on).
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-docs/results}
P=build/bin/pacemark
C=build/bin/pace-compare
mkdir -p "$OUT"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
CSV="$OUT/occlusion.csv"
echo "scene,backend,instances,culling,occlusion,frame_ms,own_ms,update_ms,drawn,occluded,image" > "$CSV"
for scene in crowd pacemark; do
  for b in gl vk; do
    for n in 100000 1000000; do
      frames=10 warmup=3
      [ "$n" -ge 1000000 ] && frames=5 warmup=4
      extra=()
      [ "$scene" = crowd ] && extra=(--buildings 4)
      for mode in "cpu off" "gpu off" "gpu on"; do
        set -- $mode
        echo "occlusion: $scene, $b, $n, --culling $1 --occlusion $2" >&2
        "$P" --scene "$scene" --backend "$b" --instances "$n" --frames "$frames" --warmup "$warmup" \
          --culling "$1" --occlusion "$2" --gpu-timers off --quiet "${extra[@]}" \
          --report "$TMP/r.json" --out "$TMP/$1-$2.png"
        image=reference
        if [ "$mode" != "cpu off" ]; then
          if "$C" "$TMP/cpu-off.png" "$TMP/$1-$2.png" > /dev/null; then image=equal; else image=different; fi
        fi
        python3 - "$TMP/r.json" "$scene" "$b" "$n" "$1" "$2" "$image" >> "$CSV" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
s = r["stages_ms"]
own = s["cull"] + s["key"] + s["sort"] + s["encode"]
print(",".join(sys.argv[2:7] + [f'{r["frame_ms"]["median"]:.1f}', f"{own:.3f}", f'{s.get("update", 0.0):.2f}', str(r["visible_instances"]),
                                 str(r["occluded_instances"]), sys.argv[7]]))
PY
      done
    done
  done
done
python3 - "$CSV" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print("| scene, backend, instances | culling | frame | own stages | update | drawn | hidden | image |")
print("|---|---|---|---|---|---|---|---|")
for r in rows:
    how = r["culling"] + (" + occlusion" if r["occlusion"] == "on" else "")
    print(f'| {r["scene"]}, {r["backend"]}, {int(r["instances"]):,} | {how} | {r["frame_ms"]} ms | {r["own_ms"]} ms | '
          f'{r["update_ms"]} ms | {int(r["drawn"]):,} | {int(r["occluded"]):,} | {r["image"]} |')
PY

# Stamped with the commit and machine, and docs/results.md written again, when OUT is docs/results.
"$(dirname "$0")/../pace.sh" results-doc "$(realpath "$CSV")"
