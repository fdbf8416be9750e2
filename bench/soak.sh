#!/usr/bin/env bash
# The soak: every backend, both pipelines and the showcase, each a long pacemark --soak run whose
# verdict says whether resident memory (after warm-up) or the live object counts grew.
#   bench/soak.sh [FRAMES] [SHOWCASE_FRAMES] [SIZE]   (defaults 10000, 2000, 320x180)
set -uo pipefail
cd "$(dirname "$0")/.."
frames=${1:-10000} showcase=${2:-2000} size=${3:-320x180}
pacemark=build/bin/pacemark
failed=0 passed=0
run() {
  echo "== pacemark --soak 600 $*"
  if "$pacemark" --soak 600 --size "$size" --quiet "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); fi
}
for backend in gl vk; do
  for pipeline in serial threaded; do
    run --backend "$backend" --pipeline "$pipeline" --frames "$frames"
  done
  run --backend "$backend" --scene showcase --frames "$showcase"
done
echo "soak: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
