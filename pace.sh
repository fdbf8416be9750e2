#!/usr/bin/env bash
# Pace's one entry point: installs what it needs, builds, benchmarks and tests.
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(cmake g++ ninja-build pkg-config libtbb-dev libglm-dev libgtest-dev libgmock-dev
          libbenchmark-dev nlohmann-json3-dev libstb-dev libtinyobjloader-dev libtinygltf-dev libmeshoptimizer-dev
          libgl-dev libegl-dev libosmesa6-dev libegl-mesa0 libgl1-mesa-dri libglx-mesa0 libglfw3-dev
          libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers
          glslang-tools glslang-dev xvfb xauth libopenmpi-dev openmpi-bin ccache doxygen gltfpack nodejs chromium)
# The npm test tools (tests/content), pinned: the Khronos glTF-Validator and glTF-Transform's CLI.
NPM_TOOLS=(gltf-validator@2.0.0-dev.3.10 @gltf-transform/cli@4.5.1)
FUZZ_PACKAGES=(clang libclang-rt-dev)
FUZZERS=(obj_text obj_file config stream_text stream_binary image capture gltf options)
JOBS=$(nproc 2>/dev/null || echo 2)

usage() {
  cat <<'USAGE'
usage: ./pace.sh COMMAND [ARGS]

  deps                  install the missing Debian packages (apt-get; sudo when not root)
  build [--debug]       deps, then configure and build into build/ (--debug: a Debug build of
                        every target into build-debug/, warnings as errors)
  bench [PACEMARK ARGS] build, then run pacemark on the default scene (gl on osmesa; add
                        --backend vk to run on Vulkan) with a trace, then an instances sweep;
                        writes out/pacemark.{png,json}, out/trace.json, out/sweep.{json,csv,svg}
  test [--sanitize]     build, then run the whole ctest suite (unit, parallel, backend,
                        conformance, window, distributed: 2-4 MPI ranks under mpirun
                        --oversubscribe; content: the glTF packers' files, with the npm
                        test tools installed into build/test-tools); --sanitize builds with ASan+UBSan in
                        build-asan/ and runs the unit label, then the backend and
                        conformance tests (Mesa's own leaks suppressed by library in
                        tests/sanitizers/lsan.supp); --sanitize=thread builds
                        with TSan in build-tsan/ and runs the parallel label
  test --update-goldens build, redraw every conformance scene and rewrite tests/golden/
                        (for review: it says which images are new or changed)
  fuzz [SECONDS]         build the libFuzzer targets (clang, ASan+UBSan) in build-fuzz/ and
                        run each for SECONDS (default 60) from its seeds in fuzz/corpus/;
                        a crash, leak or UB report fails it, and the input is kept
  soak [FRAMES] [SHOWCASE_FRAMES] [SIZE]
                        build, then soak gl and vk, serial and threaded (FRAMES, default
                        10000) and the showcase on each (default 2000 frames), at SIZE
                        (default 320x180): resident memory and live objects must stay flat
  results               build, then measure and write docs/results.md: compare on gl and vk
                        (1280x720 and 320x180), instance sweeps on gl and vk, thread
                        sweeps at 1M instances on null, gl and vk, and the crowd scene
                        (bench/crowd.sh, bench/animation.sh); files into docs/results/,
                        each stamped with the commit and machine (docs/results/stamps.tsv)
  results-doc [FILES]   stamp those of FILES that are in docs/results/ (a bench/ script's) as
                        measured now, and write docs/results.md again from docs/results/
  docs                  the API reference (doxygen over the public headers) into
                        build/docs/html; warnings in build/docs/warnings.log
  help                  this text
USAGE
}

deps() {
  local missing=()
  for p in "${PACKAGES[@]}" "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "pace.sh: installing ${missing[*]}"
  local sudo=()
  [ "$(id -u)" -ne 0 ] && sudo=(sudo)
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq "${missing[@]}"
}

# The npm test tools into build/test-tools (tests/content finds them there); true when it
# installed them now, false when they were there.
test_tools() {
  local dir=build/test-tools want="${NPM_TOOLS[*]}"
  [ -f "$dir/installed" ] && [ "$(cat "$dir/installed")" = "$want" ] && return 1
  command -v npm > /dev/null || deps npm
  echo "pace.sh: installing the test tools ${NPM_TOOLS[*]} (npm) into $dir"
  mkdir -p "$dir"
  (cd "$dir" && npm install --no-audit --no-fund --no-save --loglevel=error "${NPM_TOOLS[@]}")
  echo "$want" > "$dir/installed"
}

# fuzz SECONDS: every target, one after another; the corpus grows in build-fuzz/corpus/NAME.
fuzz() {
  local seconds=${1:-60}
  case "$seconds" in ''|*[!0-9]*) echo "pace.sh fuzz: SECONDS must be a whole number, got '$seconds'" >&2; exit 2 ;; esac
  deps "${FUZZ_PACKAGES[@]}"
  if [ ! -f build-fuzz/CMakeCache.txt ]; then
    # shellcheck disable=SC2046
    CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja $(launcher) -DCMAKE_BUILD_TYPE=RelWithDebInfo "${CHECK_BUILD[@]}" -DPACE_SANITIZE=fuzzer \
      -DPACE_BUILD_TESTS=OFF -DPACE_BUILD_BENCH=OFF
  fi
  cmake --build build-fuzz -j "$JOBS" --target "${FUZZERS[@]/#/fuzz_}"
  local failed=() runs=0
  for f in "${FUZZERS[@]}"; do
    mkdir -p "build-fuzz/corpus/$f" "build-fuzz/crashes/$f"
    echo "pace.sh fuzz: $f for ${seconds} s"
    if ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
       "build-fuzz/bin/fuzz_$f" -max_total_time="$seconds" -print_final_stats=1 -rss_limit_mb=4096 \
         -artifact_prefix="build-fuzz/crashes/$f/" "build-fuzz/corpus/$f" "fuzz/corpus/$f" \
         > "build-fuzz/$f.log" 2>&1; then
      runs=$(grep -m1 'stat::number_of_executed_units' "build-fuzz/$f.log" | awk '{print $2}')
      echo "  $f: ${runs:-?} executions, no finding"
    else
      failed+=("$f")
      tail -40 "build-fuzz/$f.log"
      echo "  $f: FINDING, input in build-fuzz/crashes/$f/ (log build-fuzz/$f.log)"
    fi
  done
  echo "fuzz: $(( ${#FUZZERS[@]} - ${#failed[@]} )) passed, ${#failed[@]} failed"
  [ ${#failed[@]} -eq 0 ]
}

# The machine a figure was measured on, as docs/results.md names it.
machine() {
  local cpu mesa
  cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)
  mesa=$(dpkg-query -W -f='${Version}' libgl1-mesa-dri 2>/dev/null | cut -d- -f1)
  echo "$(nproc) cores, ${cpu:-unknown CPU}, Mesa ${mesa:-unknown}"
}

# stamp_files FILE...: each file of docs/results/ named gets the commit (with -dirty when the tree
# has changes) and machine it was measured on in docs/results/stamps.tsv, for docs/results.md.
stamp_files() {
  local commit stamps=docs/results/stamps.tsv f name
  commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
  # The run's own outputs (docs/) do not make the tree it measured dirty.
  git diff --quiet HEAD -- . ':!docs' 2>/dev/null || commit="$commit-dirty"
  [ -f "$stamps" ] || printf 'file\tcommit\tmachine\tdate\thow\n' > "$stamps"
  for f in "$@"; do
    name=$(basename "$f")
    grep -v "^$name	" "$stamps" > "$stamps.new" || true
    mv "$stamps.new" "$stamps"
    printf '%s\t%s\t%s\t%s\tmeasured\n' "$name" "$commit" "$(machine)" "$(date -u +%F)" >> "$stamps"
  done
}

# stamp_results MARKER: every file of docs/results/ written since MARKER.
stamp_results() {
  # shellcheck disable=SC2046
  stamp_files $(find docs/results -maxdepth 1 -type f -newer "$1" ! -name stamps.tsv | sort)
}

# The compiler cache (ccache, cache outside the clone: ~/.cache/ccache unless CCACHE_DIR says
# otherwise), shared by every build folder and by clones at other paths: paths are hashed
# relative to the clone and the build folder is not hashed.
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD} CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-1}
launcher() {
  command -v ccache > /dev/null && echo "-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache"
  true
}

# The sanitizer, fuzzing and Debug builds (CI's) compile each library as a few unity sources,
# optimised as sanitizers recommend (-O1) with line tables only (-g1: enough for their reports):
# a third of the time of one source at a time with full debug information.
CHECK_BUILD=(-DCMAKE_UNITY_BUILD=ON "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG")

# configure_in DIR [CMAKE ARGS...]
configure_in() {
  local dir=$1; shift
  deps
  if [ ! -f "$dir/CMakeCache.txt" ]; then
    # shellcheck disable=SC2046
    cmake -S . -B "$dir" -G Ninja $(launcher) "$@"
  fi
}

build_in() {
  configure_in "$@"
  cmake --build "$1" -j "$JOBS"
}

cmd=${1:-help}
[ $# -gt 0 ] && shift
case "$cmd" in
  deps) deps ;;
  build)
    case "${1:-}" in
      "") build_in build ;;
      --debug) build_in build-debug -DCMAKE_BUILD_TYPE=Debug -DCMAKE_UNITY_BUILD=ON ;;  # every target, warnings as errors
      *) echo "pace.sh build: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
    esac
    ;;
  bench)
    build_in build
    mkdir -p out
    # A backend list or --compare is a comparison run: no trace, no sweep.
    single=1 sweep=1 prev=""
    for a in "$@"; do
      case "$a" in --compare|--mode|--mode=*|--backend=*,*) single="" ;; esac
      case "$a" in --scene|--scene=*) sweep="" ;; esac  # the sweep measures the pacemark scene
      [ "$prev" = "--backend" ] && case "$a" in *,*) single="" ;; esac
      prev=$a
    done
    if [ -z "$single" ]; then
      ./build/bin/pacemark --report out/pacemark.json "$@"
      echo "pace.sh: report out/pacemark.json"
      exit 0
    fi
    ./build/bin/pacemark --report out/pacemark.json --out out/pacemark.png --trace out/trace.json "$@"
    if [ -n "$sweep" ]; then
      # Figure 5.1 of the thesis: instances per second as the crowd grows.
      ./build/bin/pacemark --sweep instances=1000,8000,64000,512000,1000000 --frames 20 --warmup 2 \
        --report out/sweep.json "$@"
      # The layered frame: sky box, the crowd on the ground, a HUD.
      ./build/bin/pacemark --scene showcase --frames 1 --warmup 40 --out out/showcase.png --quiet
      # The living crowd: 10,000 agents walking, LOD levels and impostors.
      ./build/bin/pacemark --scene crowd --frames 1 --warmup 30 --out out/crowd.png --quiet
    fi
    echo "pace.sh: image out/pacemark.png, report out/pacemark.json, trace out/trace.json (Perfetto),"
    [ -n "$sweep" ] && echo "         sweep out/sweep.json and out/sweep.csv, plot out/sweep.svg, showcase out/showcase.png," \
                            "crowd out/crowd.png"
    true
    ;;
  test)
    sanitize="" update_goldens=""
    for arg in "$@"; do
      case "$arg" in
        --sanitize|--sanitize=address) sanitize=address ;;
        --sanitize=thread) sanitize=thread ;;
        --update-goldens) update_goldens=1 ;;
        *) echo "pace.sh test: unknown argument '$arg'" >&2; usage >&2; exit 2 ;;
      esac
    done
    if [ -n "$update_goldens" ]; then
      build_in build
      ./build/bin/pace-conformance --update-goldens
      echo "pace.sh: review the images (git status tests/golden; pace-compare OLD NEW --diff D.png) before committing"
    elif [ -z "$sanitize" ]; then
      deps
      # A build configured before the tools were there looks for them again.
      if test_tools && [ -f build/CMakeCache.txt ]; then cmake -S . -B build > /dev/null; fi
      build_in build
      # The window tests need a display: without one, the whole suite runs under Xvfb.
      if [ -z "${DISPLAY:-}" ]; then
        xvfb-run -a -s "-screen 0 1280x1024x24" ctest --test-dir build --output-on-failure -j "$JOBS"
      else
        ctest --test-dir build --output-on-failure -j "$JOBS"
      fi
    elif [ "$sanitize" = thread ]; then
      # The parallel tests (culling, sorting, the render thread) under ThreadSanitizer; any
      # report fails the test.
      export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1}
      configure_in build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo "${CHECK_BUILD[@]}" -DPACE_SANITIZE=thread
      cmake --build build-tsan -j "$JOBS" --target pace_parallel_tests
      ctest --test-dir build-tsan --output-on-failure -j "$JOBS" -L parallel
    else
      # The unit label under ASan+UBSan, then the backend and conformance tests on every headless
      # context: leaks inside Mesa's drivers and the validation layer are suppressed by library
      # (tests/sanitizers/lsan.supp), with the drivers kept loaded until the leak check.
      export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
      export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
      configure_in build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo "${CHECK_BUILD[@]}" -DPACE_SANITIZE=address
      cmake --build build-asan -j "$JOBS" --target pace_unit_tests pacemark pace_backend_tests pace_conformance_tests \
        pace-compare pace-conformance pace-replay pace_keep_loaded
      ctest --test-dir build-asan --output-on-failure -j "$JOBS" -L unit
      preload="$(g++ -print-file-name=libasan.so) $PWD/build-asan/lib/libpace_keep_loaded.so"
      for t in pace_backend_tests pace_conformance_tests; do
        echo "pace.sh: $t under ASan+UBSan"
        LD_PRELOAD="$preload" LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0" \
          "build-asan/bin/$t" --gtest_brief=1 --gtest_filter=-*resident_memory*  # headless only; ASan holds freed memory resident
      done
    fi
    ;;
  fuzz) fuzz "$@" ;;
  soak) build_in build; bench/soak.sh "$@" ;;
  results)
    build_in build
    mkdir -p docs/results
    marker=$(mktemp); trap 'rm -f "$marker"' EXIT
    sweep=instances=1000,8000,64000,512000,1000000
    ./build/bin/pacemark --compare --frames 50 --warmup 5 --report docs/results/compare-gl.json
    ./build/bin/pacemark --backend vk --compare --frames 50 --warmup 5 --report docs/results/compare-vk.json
    ./build/bin/pacemark --compare --size 320x180 --frames 50 --warmup 5 --report docs/results/compare-gl-320x180.json
    ./build/bin/pacemark --backend vk --compare --size 320x180 --frames 50 --warmup 5 \
      --report docs/results/compare-vk-320x180.json
    ./build/bin/pacemark --backend gl --report docs/results/default-gl.json --frames 50 --warmup 5
    ./build/bin/pacemark --backend vk --report docs/results/default-vk.json --frames 50 --warmup 5
    ./build/bin/pacemark --backend gl --sweep "$sweep" --frames 20 --warmup 2 --report docs/results/sweep-gl.json
    ./build/bin/pacemark --backend vk --sweep "$sweep" --frames 20 --warmup 2 --report docs/results/sweep-vk.json
    ./build/bin/pacemark --backend null --instances 1000000 --sweep threads=1,2 --frames 20 --warmup 3 \
      --report docs/results/threads-null.json
    # The same thread sweep on gl and vk: the CPU stages' share of a frame the device also draws.
    ./build/bin/pacemark --backend gl --instances 1000000 --sweep threads=1,2 --frames 20 --warmup 3 \
      --report docs/results/threads-gl.json
    ./build/bin/pacemark --backend vk --instances 1000000 --sweep threads=1,2 --frames 20 --warmup 3 \
      --report docs/results/threads-vk.json
    # The crowd scene at 10k, 100k and 1M agents, LOD on and off, and its update stage.
    bench/crowd.sh docs/results
    # The animated crowd against its bind pose, and skinning's own cost.
    bench/animation.sh docs/results
    stamp_results "$marker"
    ./build/bin/pace-results docs/results docs/results.md
    echo "pace.sh: docs/results/ and docs/results.md (machine: $(machine))"
    ;;
  results-doc)
    # The bench/ scripts (occlusion, devices, distributed) end here with the files they wrote:
    # those in docs/results/ are stamped as measured now and docs/results.md is written again;
    # a run into another folder leaves the docs alone.
    files=()
    for f in "$@"; do
      [ -f "$f" ] || { echo "pace.sh results-doc: no file '$f'" >&2; exit 2; }
      [ "$(dirname "$(realpath "$f")")" = "$PWD/docs/results" ] && files+=("docs/results/$(basename "$f")")
    done
    [ $# -gt 0 ] && [ ${#files[@]} -eq 0 ] && exit 0
    configure_in build
    cmake --build build -j "$JOBS" --target pace-results
    [ ${#files[@]} -eq 0 ] || stamp_files "${files[@]}"
    ./build/bin/pace-results docs/results docs/results.md
    ;;
  docs)
    # The API reference from the public headers. Each undocumented declaration is a warning
    # (build/docs/warnings.log), and any warning fails the command: CI runs it.
    deps
    mkdir -p build/docs
    doxygen docs/Doxyfile
    n=$(grep -c "warning:" build/docs/warnings.log || true)
    echo "pace.sh: API reference build/docs/html/index.html ($n doxygen warnings, build/docs/warnings.log)"
    if [ "$n" != 0 ]; then cat build/docs/warnings.log >&2; exit 1; fi
    ;;
  help|-h|--help) usage ;;
  *) echo "pace.sh: unknown command '$cmd'" >&2; usage >&2; exit 2 ;;
esac
