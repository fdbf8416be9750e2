# libpace_conformance: Pace as a cross-API conformance tool — the scenes (each a frame and what
# its image must show: probed pixels, an oracle, a golden image), run on every headless backend
# and judged against the other backends, the goldens in tests/golden and the computed pixels.
# build/bin/pace-conformance and the conformance tests (tests/conformance/) drive it; it is
# built with the tests (PACE_BUILD_TESTS).
set(PACE_CONFORMANCE_OUT ${CMAKE_BINARY_DIR}/test-output/conformance)
add_library(pace_conformance STATIC
  asset_check.cpp
  scenes.cpp
  scenes_raster.cpp
  scenes_renderer.cpp
  scenes_passes.cpp
  scenes_crowd.cpp
  scenes_skinned.cpp
  scenes_gpu.cpp
  scenes_pbr.cpp
  suite.cpp
)
target_link_libraries(pace_conformance PUBLIC pace_test_support pace_compare pace_scenes)
target_include_directories(pace_conformance PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(pace_conformance PRIVATE
  PACE_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
  PACE_CONFORMANCE_OUT_DIR="${PACE_CONFORMANCE_OUT}"
  PACE_CONFORMANCE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# Its scenes each keep helpers of the same names in their own anonymous namespaces.
set_target_properties(pace_conformance PROPERTIES UNITY_BUILD OFF)
