# The pacemark tool and the micro-benchmarks (the scenes are libpace_scenes, scenes/; the
# hand-written loops libpace_baselines, baselines/).
if(PACE_BUILD_BENCH)
  add_executable(pacemark pacemark/main.cpp pacemark/options.cpp pacemark/report.cpp pacemark/compare.cpp
                          pacemark/measure.cpp pacemark/devices.cpp pacemark/soak.cpp pacemark/sweep.cpp pacemark/svg_plot.cpp pacemark/trace.cpp)
  target_link_libraries(pacemark PRIVATE pace_scenes pace_gl pace_vk pace_baselines pace_compare pace_capture
                      nlohmann_json::nlohmann_json)
  if(PACE_HAVE_MPI)
    target_sources(pacemark PRIVATE pacemark/distributed.cpp)
    target_link_libraries(pacemark PRIVATE pace_distributed)
    target_compile_definitions(pacemark PRIVATE PACE_HAVE_MPI)
  endif()
endif()

# Micro-benchmarks (Google Benchmark): build/bin/pace-microbench. Measurements, not tests.
if(PACE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(pace-microbench micro/bench_pipeline.cpp micro/bench_composite.cpp micro/bench_bandwidth.cpp)
  target_link_libraries(pace-microbench PRIVATE pace_scenes benchmark::benchmark)
endif()
