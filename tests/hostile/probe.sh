#!/usr/bin/env bash
# probe.sh CODE PATTERN MAX_MB MAX_S COMMAND...: runs COMMAND and polls its peak resident memory
# (VmHWM, every 20 ms: a process that resets its own peak hides it from getrusage). Passes when
# it exits with CODE within MAX_S seconds, by no signal, its output holding PATTERN (a fixed
# string), its peak under MAX_MB MB. Prints one line: exit, seconds, peak, the matching line.
set -u
code=$1 pattern=$2 max_mb=$3 max_s=$4; shift 4
out=$(mktemp)
trap 'rm -f "$out"' EXIT
start=$(date +%s%N)
"$@" >"$out" 2>&1 &
pid=$!
peak=0
while kill -0 "$pid" 2>/dev/null; do
  hwm=$(awk '/^VmHWM/ {print $2}' "/proc/$pid/status" 2>/dev/null)
  if [ -n "$hwm" ] && [ "$hwm" -gt "$peak" ]; then peak=$hwm; fi
  if [ $(( ($(date +%s%N) - start) / 1000000 )) -gt $((max_s * 1000)) ]; then
    kill -9 "$pid"; wait "$pid" 2>/dev/null
    printf 'still running after %s s (peak %s MB)\n--- output ---\n' "$max_s" $((peak / 1000)); head -c 4000 "$out"; exit 1
  fi
  sleep 0.02
done
wait "$pid"; rc=$?
seconds=$(awk -v ns=$(( $(date +%s%N) - start )) 'BEGIN { printf "%.1f", ns / 1e9 }')
mb=$((peak / 1000))
if [ -n "$pattern" ]; then line=$(grep -F -m1 -- "$pattern" "$out"); else line="(no message asked for) $(head -n1 "$out")"; fi
if [ "$rc" -ge 128 ]; then printf 'killed by signal %s\n--- output ---\n' $((rc - 128)); head -c 4000 "$out"; exit 1; fi
if [ "$rc" -ne "$code" ]; then printf 'expected exit %s, got %s\n--- output ---\n' "$code" "$rc"; head -c 4000 "$out"; exit 1; fi
if [ -z "$line" ]; then printf 'output lacks: %s\n--- output ---\n' "$pattern"; head -c 4000 "$out"; exit 1; fi
if [ "$mb" -ge "$max_mb" ]; then printf 'peak %s MB, over %s MB\n' "$mb" "$max_mb"; exit 1; fi
printf 'probe: exit %s in %s s, peak %s MB: %s\n' "$rc" "$seconds" "$mb" "$line"
