#!/usr/bin/env bash
# What a Vulkan frame costs on lavapipe against a GL frame on llvmpipe, on the Pacemark scene
# (backend_vk/README.md, "A frame on lavapipe against GL"): bench/vk_frame_cost.sh [OUT_DIR]
# (default out/vk-frame-cost).
#  1. gl and vk interleaved in one process, each frame timed to completion, at 1280x720 and
#     320x180, three runs each (interleaved.txt);
#  2. the CPU time of a frame by library, on one core with llvmpipe's rasterizer threads off
#     (LP_NUM_THREADS=0), so that every part runs serially and adds up: perf samples of runs of
#     100 and 400 frames, differenced so that start-up cancels (per-library.csv). Needs perf
#     (Debian: linux-perf); without it, step 2 is skipped with a note.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-out/vk-frame-cost}
P=build/bin/pacemark
mkdir -p "$OUT"

: > "$OUT/interleaved.txt"
for size in 1280x720 320x180; do
  for run in 1 2 3; do
    echo "vk frame cost: interleaved, $size, run $run"
    "$P" --backend gl,vk --frames 60 --gpu-timers off --size "$size" | grep -E '^  (gl|vk) ' | sed "s/^/$size run $run: /" \
      >> "$OUT/interleaved.txt"
  done
done
cat "$OUT/interleaved.txt"

if ! command -v perf > /dev/null; then
  echo "vk frame cost: perf not found (apt-get install linux-perf); per-library costs skipped"
  exit 0
fi
core=0
echo "backend,library,ms_per_frame" > "$OUT/per-library.csv"
for b in gl vk; do
  for n in 100 400; do
    echo "vk frame cost: $b, $n frames on core $core, rasterizer threads off, under perf"
    LP_NUM_THREADS=0 taskset -c "$core" perf record -q -e task-clock -c 100000 -o "$OUT/$b-$n.data" \
      "$P" --backend "$b" --frames "$n" --warmup 10 --gpu-timers off --size "${PERF_SIZE:-1280x720}" --quiet > /dev/null
    perf report -i "$OUT/$b-$n.data" --no-children -n --sort dso 2> /dev/null | grep '%' | grep -v '^#' > "$OUT/$b-$n.txt"
  done
  # One sample is 0.1 ms of task clock; the 300 frames between the runs are what the difference holds.
  python3 - "$OUT/$b-100.txt" "$OUT/$b-400.txt" "$b" >> "$OUT/per-library.csv" <<'PY'
import re, sys
def load(path):
    out = {}
    for line in open(path):
        f = line.split(None, 2)
        name = re.sub(r"^\[JIT\].*", "[JIT] (shaders)", f[2].strip())
        out[name] = out.get(name, 0) + int(f[1])
    return out
lo, hi = load(sys.argv[1]), load(sys.argv[2])
total = 0.0
for name in sorted(set(lo) | set(hi), key=lambda k: -(hi.get(k, 0) - lo.get(k, 0))):
    ms = (hi.get(name, 0) - lo.get(name, 0)) * 0.1 / 300
    total += ms
    if abs(ms) >= 0.02:
        print(f"{sys.argv[3]},{name},{ms:.3f}")
print(f"{sys.argv[3]},total,{total:.3f}")
PY
  rm -f "$OUT/$b-100.data" "$OUT/$b-400.data"
done
cat "$OUT/per-library.csv"
