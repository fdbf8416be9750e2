#!/usr/bin/env bash
# run.sh BIN_DIR OUT_DIR [PACE_COMPARE]: runs the examples as a user would and checks what they show:
# custom_shader draws the same image on gl and vk; window (the application's GL context) and
# vulkan_app (the application's Vulkan surface) draw 20 frames, resize their window half way,
# end at the new size, and their last frames are the same picture. Needs a display (Xvfb).
set -euo pipefail
bin=$1 out=$2 compare=${3:-$1/pace-compare}
mkdir -p "$out"
"$bin/custom_shader" "$out"
"$compare" "$out/custom_shader-gl.png" "$out/custom_shader-vk.png" | grep -q ": equal" \
  || { echo "examples: custom_shader's gl and vk images differ"; exit 1; }
for example in window vulkan_app; do
  log=$("$bin/$example" --frames 20 --resize 480x300 --out "$out/$example.png")
  echo "$log"
  grep -q "20 frames of .* last frame 480x300" <<< "$log" || { echo "examples: $example did not follow its resize"; exit 1; }
done
"$compare" "$out/window.png" "$out/vulkan_app.png" | grep -q ": equal" \
  || { echo "examples: window's and vulkan_app's frames differ"; "$compare" "$out/window.png" "$out/vulkan_app.png"; exit 1; }
echo "examples: passed"
