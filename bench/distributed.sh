#!/usr/bin/env bash
# Frames over MPI ranks (docs/findings.md, "Several machines (MPI)"): bench/distributed.sh [OUT_DIR] (default
# docs/results). mpirun -np N pacemark --distributed S for N = 1 to 4 ranks on this machine: the
# Pacemark grid of 100,000 boxes at 1280x720 and 3840x2160, sort-last and sort-first, gl and vk,
# each run beside rank 0 drawing the whole grid alone (alternating blocks of frames); then the
# crowd scene of 100,000 agents split sort-last, for each rank's render time as the crowd splits.
# Writes distributed.csv and distributed-crowd.csv there and prints them as Markdown tables.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-docs/results}
P=build/bin/pacemark
command -v mpirun > /dev/null || { echo "bench/distributed.sh: mpirun not found (./pace.sh deps installs OpenMPI)" >&2; exit 1; }
[ -x "$P" ] || { echo "bench/distributed.sh: build first (./pace.sh build)" >&2; exit 1; }
# mpirun refuses root unless told. Shared memory keeps Open MPI's single copy (CMA) where the
# machine allows it: without it (the tests' setting, for containers) a frame's swap takes 2.5x longer.
# No binding: mpirun binds each of 2 ranks or fewer to one core, where the rank's render thread,
# Mesa's rasterizer threads and its workers would share it (one rank's frame then takes 1.5x).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_hwloc_base_binding_policy=none
mkdir -p "$OUT"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
summarise() {  # report.json >> csv
  python3 - "$1" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
ranks = r["per_rank"]
f = r["frame_ms"]
print(",".join([r["backend"], r["size"], r["split"], str(r["ranks"]), r["compositing"], f'{f["ranks"]:.1f}', f'{f["one_rank"]:.1f}',
                f'{r["ratio_to_one_rank"]:.2f}', f'{max(x["render_ms"] for x in ranks):.1f}',
                f'{max(x["composite_ms"] for x in ranks):.2f}', f'{max(x["wait_for_slowest_ms"] for x in ranks):.1f}',
                f'{max(x["bytes_sent_per_frame"] + x["bytes_received_per_frame"] for x in ranks):.0f}',
                f'{sum(x["bytes_sent_per_frame"] for x in ranks):.0f}',
                "equal" if r["image_equal_to_one_rank"] else "different"]))
PY
}
CSV="$OUT/distributed.csv"
echo "backend,size,split,ranks,compositing,frame_ms,one_rank_ms,ratio,slowest_render_ms,slowest_composite_ms,most_wait_ms,most_bytes_rank,bytes_sent_all,image" > "$CSV"
for b in gl vk; do
  for size in 1280x720 3840x2160; do
    for split in sort-last sort-first; do
      for n in 1 2 3 4; do
        echo "distributed: $b, $size, $split, $n ranks" >&2
        mpirun --oversubscribe -np "$n" "$P" --distributed "$split" --backend "$b" --size "$size" --instances 100000 \
          --frames 10 --warmup 2 --quiet --report "$TMP/r.json"
        summarise "$TMP/r.json" >> "$CSV"
      done
    done
  done
done
CROWD="$OUT/distributed-crowd.csv"
echo "ranks,frame_ms,one_rank_ms,render_ms_per_rank,composite_ms_per_rank,pixels_different" > "$CROWD"
for n in 1 2 3 4; do
  echo "distributed: the crowd, 100,000 agents, sort-last, $n ranks" >&2
  mpirun --oversubscribe -np "$n" "$P" --distributed sort-last --scene crowd --instances 100000 --frames 10 --warmup 2 \
    --quiet --report "$TMP/c.json" || true  # the frame may differ from one rank's by a few tied pixels (docs/findings.md)
  python3 - "$TMP/c.json" >> "$CROWD" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
ranks = r["per_rank"]
print(",".join([str(r["ranks"]), f'{r["frame_ms"]["ranks"]:.1f}', f'{r["frame_ms"]["one_rank"]:.1f}',
                " ".join(f'{x["render_ms"]:.1f}' for x in ranks), " ".join(f'{x["composite_ms"]:.2f}' for x in ranks),
                str(r["pixels_different_from_one_rank"])]))
PY
done
python3 - "$CSV" "$CROWD" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print("| backend, size | split | ranks | frame | one rank | ratio | slowest render | slowest composite | most wait | most bytes a rank moves | image |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for r in rows:
    mib = float(r["most_bytes_rank"]) / (1 << 20)
    print(f'| {r["backend"]}, {r["size"]} | {r["split"]} ({r["compositing"]}) | {r["ranks"]} | {r["frame_ms"]} ms | {r["one_rank_ms"]} ms | '
          f'{r["ratio"]} | {r["slowest_render_ms"]} ms | {r["slowest_composite_ms"]} ms | {r["most_wait_ms"]} ms | {mib:.1f} MiB | {r["image"]} |')
print()
print("| ranks | frame | one rank | render per rank | composite per rank | pixels unlike one rank's |")
print("|---|---|---|---|---|---|")
for r in csv.DictReader(open(sys.argv[2])):
    print(f'| {r["ranks"]} | {r["frame_ms"]} ms | {r["one_rank_ms"]} ms | {r["render_ms_per_rank"]} ms | {r["composite_ms_per_rank"]} ms | {r["pixels_different"]} |')
PY

# Stamped with the commit and machine, and docs/results.md written again, when OUT is docs/results.
"$(dirname "$0")/../pace.sh" results-doc "$(realpath "$CSV")" "$(realpath "$CROWD")"
