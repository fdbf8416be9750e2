#!/usr/bin/env bash
# The crowd scene's figures (docs/guide.md, "Crowds"): bench/crowd.sh [OUT_DIR] [bound] (default
# docs/results; with `bound`, the memory-bound figures alone).
#  - 10k, 100k and 1M agents on null, gl and vk, LOD on and off: frame time, every stage and the
#    triangles drawn (crowd-BACKEND-N[-lodoff].json). A GL or Vulkan frame of 1M full figures is
#    1.8G triangles (minutes on llvmpipe), so LOD off runs there up to 100k;
#  - the pixels LOD changes at 100k: the same frozen frame with LOD on and off, compared at a
#    tolerance of 8/255 (crowd-100k-pixels.json, and both images);
#  - the update stage at 1M on one and two threads, and a moving frame against a standing
#    one, on null: eight interleaved runs each, warmed up past the instance buffer's six
#    regions so that no measured frame first-touches its pages (crowd-update.csv);
#  - the walking crowd at 1M on null against the memory bound: the bytes each stage reads and
#    writes per agent and per visible agent, the time they take at the machine's memory
#    bandwidth (pace-microbench bm_bandwidth_copy, measured before and after in the same run),
#    and each stage's median over five interleaved runs on one and two threads (crowd-bound.csv).
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-docs/results}
P=build/bin/pacemark
C=build/bin/pace-compare
mkdir -p "$OUT"

# The memory-bound figures (crowd-bound.csv).
bound() {
echo "crowd: 1M agents on null against the memory bound"
local dir
dir=$(mktemp -d)
build/bin/pace-microbench --benchmark_filter=bm_bandwidth --benchmark_format=json > "$dir/bandwidth-before.json"
for run in 1 2 3 4 5; do
  for t in 1 2; do
    "$P" --backend null --scene crowd --instances 1000000 --threads "$t" --frames 20 --warmup 8 --quiet \
      --report "$dir/run-$run-$t.json"
  done
done
build/bin/pace-microbench --benchmark_filter=bm_bandwidth --benchmark_format=json > "$dir/bandwidth-after.json"
python3 - "$dir" > "$OUT/crowd-bound.csv" <<'PY'
import glob, json, statistics, sys
d = sys.argv[1]
copy = [b["bytes_per_second"] for f in ("before", "after")
        for b in json.load(open(f"{d}/bandwidth-{f}.json"))["benchmarks"] if b["name"] == "bm_bandwidth_copy"]
gbs = statistics.median(copy) / 1e9  # bytes read and written per second, one thread
runs = {t: [json.load(open(f)) for f in sorted(glob.glob(f"{d}/run-*-{t}.json"))] for t in (1, 2)}
agents = runs[1][0]["instances"]
visible = statistics.median(r["visible_instances"] for r in runs[1])
# What each stage reads and writes (bytes), per agent and per visible agent:
#  update: its own state (velocity 8, schedule 12) and the position (12), then the step's events
#          (1); writes the schedule's place (4), the position (12) and the events (1) (the
#          velocity only where an agent turns, the animation only where one fades: rare);
#  cull:   position 12, rotation 16, scale 4, variant 1, level 1; writes mask 1, distance 4,
#          level 1 and the (level, variant) number 2;
#  key:    the mask; per visible, its (level, variant) number and level; writes its source 8 and
#          place 4 (a queue group and sort word only for the few of depth-sorted levels);
#  encode: per visible, its place 4 and source 8, position, rotation, scale, tint, animation (52);
#          writes its 64-byte record.
# "frame, the least": the state read once (53) and each visible record written once with an
# 8-byte sort word.
model = [("update", 33 + 17, 0), ("cull", 34 + 8, 0), ("key", 1, 3 + 12), ("sort", 0, 0), ("encode", 0, 64 + 64)]
med = lambda t, s: statistics.median(r["stages_ms"][s] for r in runs[t])
frame = lambda t: statistics.median(r["frame_ms"]["median"] for r in runs[t])
print("stage,bytes per agent,bytes per visible,MB,bound ms,1 thread ms,x bound,2 threads ms,speed-up")
def row(name, per_agent, per_visible, t1, t2):
    mb = (agents * per_agent + visible * per_visible) / 1e6
    bound = mb / gbs
    x = f"{t1 / bound:.1f}" if bound > 0 else "-"
    print(f"{name},{per_agent},{per_visible},{mb:.1f},{bound:.2f},{t1:.2f},{x},{t2:.2f},{t1 / t2 if t2 > 0 else 0:.2f}")
for name, a, v in model:
    row(name, a, v, med(1, name), med(2, name))
row("frame as built", sum(m[1] for m in model), sum(m[2] for m in model), frame(1), frame(2))
row("frame at the least", 53, 72, frame(1), frame(2))
print(f"copy bandwidth {gbs:.1f} GB/s; {agents} agents; {visible:.0f} visible,,,,,,,,")
PY
rm -rf "$dir"
}
if [ "${2:-}" = bound ]; then
  bound
  echo "crowd: $OUT/crowd-bound.csv"
  exit 0
fi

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
bound
echo "crowd: $OUT/crowd-*.json, $OUT/crowd-update.csv, $OUT/crowd-bound.csv, $OUT/crowd-100k-pixels.json"
