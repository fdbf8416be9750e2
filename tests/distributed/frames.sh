#!/usr/bin/env bash
# frames.sh MPIEXEC PACEMARK OUTDIR RANKS SPLIT BACKEND [PACEMARK ARGS...]: the frame composited
# over RANKS processes must equal the one drawn whole by one rank (pacemark checks that itself,
# and exits 1 otherwise) and the one composited from RANKS devices in one process, to the bit.
set -u
mpiexec=$1 pacemark=$2 out=$3 ranks=$4 split=$5 backend=$6
shift 6
mkdir -p "$out"
# Shared memory without cross-process single copy: it needs ptrace rights containers withhold.
"$mpiexec" --oversubscribe --mca btl_vader_single_copy_mechanism none -np "$ranks" \
  "$pacemark" --distributed "$split" --backend "$backend" --quiet --out "$out/ranks.png" --report "$out/ranks.json" "$@" \
  > "$out/ranks.log" 2>&1
rc=$?
cat "$out/ranks.log"
if [ "$rc" -ne 0 ]; then
  echo "FAIL: $ranks ranks, $split, $backend: the run failed (exit $rc) or its frame differs from one rank's"
  cat "$out/ranks.json" 2>/dev/null
  exit 1
fi
# The API's own validation (VK_INSTANCE_LAYERS, KHR_debug) on every rank: nothing may be reported.
if grep -qE "vk validation|gl debug" "$out/ranks.log"; then echo "FAIL: a rank's validation reported"; exit 1; fi
grep -q '"image_equal_to_one_rank": true' "$out/ranks.json" || { echo "FAIL: the report says the frames differ"; exit 1; }
if ! "$pacemark" --devices "$ranks" --split "$split" --backend "$backend" --quiet --out "$out/devices.png" "$@"; then
  echo "FAIL: $ranks devices in one process, $split, $backend"
  exit 1
fi
if ! cmp -s "$out/ranks.png" "$out/devices.png"; then
  echo "FAIL: $ranks ranks and $ranks devices in one process give different frames ($out/ranks.png, $out/devices.png)"
  exit 1
fi
echo "ok: $ranks ranks, $split, $backend: the composited frame equals one rank's and $ranks devices' in one process"
