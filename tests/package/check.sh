#!/usr/bin/env bash
# Pace as an application sees it (run by .ci/run): tests/package/check.sh [BUILD_DIR]
#  1. installs the build (default build/) into a fresh prefix;
#  2. configures and builds examples/ as a project of its own with find_package(pace), runs
#     hello (null, gl and vk) and compares the gl and vk images, then runs custom_shader,
#     window and vulkan_app (under Xvfb where there is no display) with a resize;
#  3. builds an application that adds Pace with add_subdirectory, with no build type, Debug and
#     clang: a warning of its own stays a warning, its -Werror code using Pace's descriptors builds;
#  4. finds the package with COMPONENTS frame: only frame's libraries and dependencies loaded.
# Pace's own Debug build (warnings as errors) is .ci/run's, beside this.
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD=${1:-build}
# Inside the clone, not a temporary folder: the compiler cache's base directory is the clone, so
# these builds' paths are the same from run to run and a warm cache serves them.
case $BUILD in /*) WORK="$BUILD/package-check" ;; *) WORK="$PWD/$BUILD/package-check" ;; esac
rm -rf "$WORK"
mkdir -p "$WORK"
trap 'rm -rf "$WORK"' EXIT
jobs=${PACE_JOBS:-2}
launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD} CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-1}
fi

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

# subdirectory NAME [CMAKE ARGS...]: the application of tests/package/subdirectory, built with Pace
# as a subdirectory; its own warning must show (and stay a warning), its strict code must build.
subdirectory() {
  local name=$1; shift
  echo "package: an application with Pace as a subdirectory ($name)"
  cmake -S tests/package/subdirectory -B "$WORK/sub-$name" -G Ninja -DPACE_SOURCE_DIR="$PWD" "${launcher[@]}" "$@" \
    > "$WORK/sub-$name.log" 2>&1 || { tail -30 "$WORK/sub-$name.log"; exit 1; }
  if ! cmake --build "$WORK/sub-$name" -j "$jobs" --target app strict > "$WORK/sub-$name-build.log" 2>&1; then
    echo "package: the subdirectory build ($name) failed:"; tail -30 "$WORK/sub-$name-build.log"; exit 1
  fi
  grep -q -- '-Wunused-variable' "$WORK/sub-$name-build.log" \
    || { echo "package: the application's own warning did not show ($name)"; exit 1; }
  if grep -E "^(/|\.\./).*(warning|error):" "$WORK/sub-$name-build.log" | grep -v "subdirectory/app.cpp"; then
    echo "package: Pace's own code warned in the application's build ($name)"; exit 1
  fi
  "$WORK/sub-$name/app"
  "$WORK/sub-$name/strict" > /dev/null
}
# No build type: Pace says so and builds its own libraries optimised.
subdirectory none
grep -q "pace: the project sets no CMAKE_BUILD_TYPE" "$WORK/sub-none.log" \
  || { echo "package: no notice for a parent without a build type"; exit 1; }
grep -q -- "-O2" "$WORK/sub-none/build.ninja" || { echo "package: Pace not optimised without a build type"; exit 1; }
subdirectory debug -DCMAKE_BUILD_TYPE=Debug
subdirectory clang -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++

echo "package: find_package(pace COMPONENTS frame) finds only what frame needs"
cmake -S tests/package/components -B "$WORK/components" -G Ninja -DCMAKE_PREFIX_PATH="$WORK/prefix" \
  > "$WORK/components.log" 2>&1 || { tail -30 "$WORK/components.log"; exit 1; }
cmake --build "$WORK/components" > "$WORK/components-build.log" 2>&1 || { tail -30 "$WORK/components-build.log"; exit 1; }
"$WORK/components/frame_only"

echo "package: passed"
