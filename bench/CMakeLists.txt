# The Pacemark scene (shared with the tests) and the pacemark tool.
add_library(pace_pacemark_scene STATIC pacemark/pacemark_scene.cpp)
target_include_directories(pace_pacemark_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/pacemark)
target_link_libraries(pace_pacemark_scene PUBLIC pace_core)

if(PACE_BUILD_BENCH)
  # Hand-written GL baselines: raw GL through the backend's loader and contexts, no renderer.
  add_library(pace_gl_baselines STATIC baselines/gl_baselines.cpp)
  target_include_directories(pace_gl_baselines PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/baselines
                             PRIVATE ${PROJECT_SOURCE_DIR}/backend_gl/src)
  target_link_libraries(pace_gl_baselines PUBLIC pace_core PRIVATE pace_gl pace_pacemark_scene)

  add_executable(pacemark pacemark/main.cpp pacemark/options.cpp pacemark/report.cpp pacemark/compare.cpp
                          pacemark/measure.cpp pacemark/sweep.cpp pacemark/svg_plot.cpp pacemark/trace.cpp)
  target_link_libraries(pacemark PRIVATE pace_pacemark_scene pace_gl pace_vk pace_gl_baselines pace_compare
                      nlohmann_json::nlohmann_json)
endif()

# Micro-benchmarks (Google Benchmark): build/bin/pace-microbench. Measurements, not tests.
if(PACE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(pace-microbench micro/bench_pipeline.cpp)
  target_link_libraries(pace-microbench PRIVATE pace_pacemark_scene benchmark::benchmark)
endif()
