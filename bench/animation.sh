#!/usr/bin/env bash
# The animated crowd against the same crowd in its bind pose (docs/guide.md, "Animated crowds"):
# bench/animation.sh [OUT_DIR] (default docs/results).
#  - CPU: 10k, 100k and 1M agents on null (the frame is Pace's CPU work), --animation on and off
#    interleaved, five runs each: frame and stage medians (animation-cpu.csv);
#  - GPU: the same on gl and vk (10k and 100k: 5 frames; 1M: 3), interleaved, two runs each:
#    frame time, draws and the skinned levels' triangles, from which skinned vertices per second
#    (animation-gpu.csv);
#  - skinning itself: 10k agents all at the full figure (--lod off), skinned against unskinned,
#    on gl and vk (animation-skinning.csv).
# Prints a summary of medians and the on/off ratios.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-docs/results}
P=build/bin/pacemark
mkdir -p "$OUT"
row() {  # report.json backend agents animation run -> a CSV row
  python3 - "$@" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
s = r["stages_ms"]
cpu = s["update"] + s["cull"] + s["key"] + s["sort"] + s["encode"]
# Every triangle but the impostors' two is a skinned mesh level's (and the ground's two).
skinned_triangles = r["triangles"] - 2 * r["lod_instances"][-1] - 2
print(f"{sys.argv[2]},{sys.argv[3]},{sys.argv[4]},{sys.argv[5]},{r['frame_ms']['median']:.3f},{cpu:.3f},"
      f"{s['update']:.3f},{s['cull']:.3f},{s['key']:.3f},{s['sort']:.3f},{s['encode']:.3f},{r['draw_calls']},{skinned_triangles}")
PY
}
header="backend,agents,animation,run,frame_ms,pace_cpu_ms,update_ms,cull_ms,key_ms,sort_ms,encode_ms,draws,skinned_triangles"
echo "$header" > "$OUT/animation-cpu.csv"
for run in 1 2 3 4 5; do
  for n in 10000 100000 1000000; do
    for anim in on off; do
      echo "animation: null, $n agents, animation $anim, run $run"
      "$P" --backend null --scene crowd --instances "$n" --animation "$anim" --frames 20 --warmup 6 --quiet --report "$OUT/animation-run.json"
      row "$OUT/animation-run.json" null "$n" "$anim" "$run" >> "$OUT/animation-cpu.csv"
    done
  done
done
echo "$header" > "$OUT/animation-gpu.csv"
for run in 1 2; do
  for b in gl vk; do
    for n in 10000 100000 1000000; do
      frames=5
      [ "$n" -ge 1000000 ] && frames=3
      for anim in on off; do
        echo "animation: $b, $n agents, animation $anim, run $run"
        "$P" --backend "$b" --scene crowd --instances "$n" --animation "$anim" --frames "$frames" --warmup 2 --quiet \
          --report "$OUT/animation-run.json"
        row "$OUT/animation-run.json" "$b" "$n" "$anim" "$run" >> "$OUT/animation-gpu.csv"
      done
    done
  done
done
# Skinning's own cost: 10k agents all at the full figure (--lod off, 18 M triangles drawn a frame).
echo "$header" > "$OUT/animation-skinning.csv"
for run in 1 2; do
  for b in gl vk; do
    for anim in on off; do
      echo "animation: $b, 10000 agents at level 0, animation $anim, run $run"
      "$P" --backend "$b" --scene crowd --instances 10000 --lod off --animation "$anim" --frames 2 --warmup 1 --quiet \
        --report "$OUT/animation-run.json"
      row "$OUT/animation-run.json" "$b" 10000 "$anim" "$run" >> "$OUT/animation-skinning.csv"
    done
  done
done
rm -f "$OUT/animation-run.json"
python3 - "$OUT/animation-cpu.csv" "$OUT/animation-gpu.csv" "$OUT/animation-skinning.csv" <<'PY'
import csv, statistics, sys
def load(path):
    rows = list(csv.DictReader(open(path)))
    out = {}
    for r in rows:
        out.setdefault((r["backend"], int(r["agents"]), r["animation"]), []).append(r)
    return out
def med(rows, key): return statistics.median(float(r[key]) for r in rows)
cpu = load(sys.argv[1])
print("| agents | Pace CPU ms, animation on | off | on / off | frame ms on | off | draws on / off |")
print("|---:|---:|---:|---:|---:|---:|---:|")
for n in (10000, 100000, 1000000):
    on, off = cpu[("null", n, "on")], cpu[("null", n, "off")]
    print(f"| {n:,} | {med(on, 'pace_cpu_ms'):.3f} | {med(off, 'pace_cpu_ms'):.3f} | {med(on, 'pace_cpu_ms') / med(off, 'pace_cpu_ms'):.3f} "
          f"| {med(on, 'frame_ms'):.3f} | {med(off, 'frame_ms'):.3f} | {on[0]['draws']} / {off[0]['draws']} |")
gpu = load(sys.argv[2])
print()
print("| backend | agents | frame ms, animation on | off | on / off | draws | skinned triangles | skinned vertices / s |")
print("|---|---:|---:|---:|---:|---:|---:|---:|")
for b in ("gl", "vk"):
    for n in (10000, 100000, 1000000):
        on, off = gpu[(b, n, "on")], gpu[(b, n, "off")]
        f_on, f_off = med(on, "frame_ms"), med(off, "frame_ms")
        tris = med(on, "skinned_triangles")
        print(f"| {b} | {n:,} | {f_on:.1f} | {f_off:.1f} | {f_on / f_off:.2f} | {on[0]['draws']} | {tris:,.0f} | {3 * tris / (f_on / 1000) / 1e6:.1f} M |")
skin = load(sys.argv[3])
print()
print("| backend | 10k agents at level 0: frame ms, skinned | bind pose, unskinned | skinned / unskinned | skinned vertices / s |")
print("|---|---:|---:|---:|---:|")
for b in ("gl", "vk"):
    on, off = skin[(b, 10000, "on")], skin[(b, 10000, "off")]
    f_on, f_off = med(on, "frame_ms"), med(off, "frame_ms")
    tris = med(on, "skinned_triangles")
    print(f"| {b} | {f_on:,.0f} | {f_off:,.0f} | {f_on / f_off:.2f} | {3 * tris / (f_on / 1000) / 1e6:.1f} M |")
PY
