#!/usr/bin/env bash
# Several devices in one process (docs/findings.md, "Several devices"): bench/devices.sh [OUT_DIR]
# (default docs/results). The Pacemark grid of 100,000 boxes at 1280x720 and 3840x2160, drawn by
# 2, 3 and 4 devices, sort-last and sort-first, on gl and vk (pacemark --devices N --split S),
# each run beside one device in the same process; per run the median frame with N devices and
# with one, their ratio, the composite's time, the bytes read back a frame, the slowest device's
# time to its pixels, and whether the composited frame equals the one device's. Writes
# devices.csv there and prints it as a Markdown table.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-docs/results}
P=build/bin/pacemark
mkdir -p "$OUT"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
CSV="$OUT/devices.csv"
echo "backend,size,split,devices,frame_ms,one_device_ms,ratio,composite_ms,bytes,slowest_device_ms,image" > "$CSV"
for b in gl vk; do
  for size in 1280x720 3840x2160; do
    for split in sort-last sort-first; do
      for n in 2 3 4; do
        echo "devices: $b, $size, $split, $n devices" >&2
        "$P" --backend "$b" --size "$size" --instances 100000 --devices "$n" --split "$split" --frames 10 --warmup 2 \
          --quiet --report "$TMP/r.json"
        python3 - "$TMP/r.json" >> "$CSV" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
f = r["frame_ms"]
print(",".join([r["backend"], r["size"], r["split"], str(r["devices"]), f'{f["devices"]:.1f}', f'{f["one_device"]:.1f}',
                f'{r["ratio_to_one_device"]:.2f}', f'{r["composite_ms"]:.2f}', str(r["bytes_per_frame"]),
                f'{max(r["device_ms"]):.1f}', "equal" if r["image_equal_to_one_device"] else "different"]))
PY
      done
    done
  done
done
python3 - "$CSV" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print("| backend, size | split | devices | frame | one device | ratio | composite | read back a frame | slowest device | image |")
print("|---|---|---|---|---|---|---|---|---|---|")
for r in rows:
    print(f'| {r["backend"]}, {r["size"]} | {r["split"]} | {r["devices"]} | {r["frame_ms"]} ms | {r["one_device_ms"]} ms | '
          f'{r["ratio"]} | {r["composite_ms"]} ms | {int(r["bytes"]) / 2**20:.1f} MiB | {r["slowest_device_ms"]} ms | {r["image"]} |')
PY

# Stamped with the commit and machine, and docs/results.md written again, when OUT is docs/results.
"$(dirname "$0")/../pace.sh" results-doc "$(realpath "$CSV")"
