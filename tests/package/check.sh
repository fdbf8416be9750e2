#!/usr/bin/env bash
# Pace as an application sees it (run by .ci/run): tests/package/check.sh [BUILD_DIR]
#  1. installs the build (default build/) into a fresh prefix;
#  2. configures and builds examples/ as a project of its own with find_package(pace), runs
#     hello (null, gl and vk) and compares the gl and vk images, then runs custom_shader,
#     window and vulkan_app (under Xvfb where there is no display) with a resize;
#  3. builds an application that adds Pace with add_subdirectory and has a warning of its own.
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD=${1:-build}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
jobs=${PACE_JOBS:-2}

echo "package: installing $BUILD into a fresh prefix"
cmake --install "$BUILD" --prefix "$WORK/prefix" > "$WORK/install.log"
test -f "$WORK/prefix/include/pace/pace.hpp"
test -f "$WORK/prefix/lib/cmake/pace/paceConfigVersion.cmake"

echo "package: examples/ against the installed package"
cmake -S examples -B "$WORK/examples" -G Ninja -DCMAKE_PREFIX_PATH="$WORK/prefix" -DCMAKE_BUILD_TYPE=Release > "$WORK/examples.log"
cmake --build "$WORK/examples" -j "$jobs" > "$WORK/examples-build.log"
"$WORK/examples/hello" "$WORK"
"$BUILD/bin/pace-compare" "$WORK/hello-gl.png" "$WORK/hello-vk.png"
if [ -n "${DISPLAY:-}" ]; then
  tests/examples/run.sh "$WORK/examples" "$WORK/examples-out" "$BUILD/bin/pace-compare"
else
  xvfb-run -a -s "-screen 0 1280x1024x24" tests/examples/run.sh "$WORK/examples" "$WORK/examples-out" "$BUILD/bin/pace-compare"
fi

echo "package: an application with Pace as a subdirectory"
cmake -S tests/package/subdirectory -B "$WORK/subdirectory" -G Ninja -DPACE_SOURCE_DIR="$PWD" \
  -DCMAKE_BUILD_TYPE=Release > "$WORK/subdirectory.log"
if ! cmake --build "$WORK/subdirectory" -j "$jobs" --target app > "$WORK/subdirectory-build.log" 2>&1; then
  echo "package: the subdirectory build failed:"; tail -30 "$WORK/subdirectory-build.log"; exit 1
fi
grep -q -- '-Wunused-variable' "$WORK/subdirectory-build.log" \
  || { echo "package: the application's own warning did not show"; exit 1; }
"$WORK/subdirectory/app"
echo "package: passed"
