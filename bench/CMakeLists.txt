# The Pacemark scene (shared with the tests) and the pacemark tool.
pkg_check_modules(glfw3 REQUIRED IMPORTED_TARGET glfw3)
add_library(pace_pacemark_scene STATIC pacemark/pacemark_scene.cpp pacemark/showcase.cpp pacemark/showcase_controls.cpp)
target_include_directories(pace_pacemark_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/pacemark)
target_link_libraries(pace_pacemark_scene PUBLIC pace_core pace_passes pace_assets pace_config PRIVATE PkgConfig::glfw3)

if(PACE_BUILD_BENCH)
  # Hand-written baselines: raw GL through the backend's loader and contexts, raw Vulkan through
  # the loader; no renderer. The Vulkan shaders become SPIR-V headers at build time.
  find_package(Vulkan REQUIRED)
  find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
  set(baseline_spirv_dir ${CMAKE_CURRENT_BINARY_DIR}/baseline_spirv)
  set(baseline_spirv)
  foreach(name vk_ideal.vert vk_naive.vert vk_flat.frag)
    string(REPLACE "." "_" var ${name})
    add_custom_command(OUTPUT ${baseline_spirv_dir}/${name}.h
      COMMAND ${CMAKE_COMMAND} -E make_directory ${baseline_spirv_dir}
      COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.3 --vn ${var} -o ${baseline_spirv_dir}/${name}.h
              ${CMAKE_CURRENT_SOURCE_DIR}/baselines/shaders/${name}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/baselines/shaders/${name}
      COMMENT "Compiling baseline shader ${name} to SPIR-V" VERBATIM)
    list(APPEND baseline_spirv ${baseline_spirv_dir}/${name}.h)
  endforeach()
  add_library(pace_baselines STATIC baselines/baseline.cpp baselines/gl_baseline.cpp baselines/vk_baseline.cpp
                                    ${baseline_spirv})
  target_include_directories(pace_baselines PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/baselines
                             PRIVATE ${PROJECT_SOURCE_DIR}/backend_gl/src ${baseline_spirv_dir})
  target_link_libraries(pace_baselines PUBLIC pace_core PRIVATE pace_gl pace_pacemark_scene Vulkan::Vulkan)

  add_executable(pacemark pacemark/main.cpp pacemark/options.cpp pacemark/report.cpp pacemark/compare.cpp
                          pacemark/measure.cpp pacemark/soak.cpp pacemark/sweep.cpp pacemark/svg_plot.cpp pacemark/trace.cpp)
  target_link_libraries(pacemark PRIVATE pace_pacemark_scene pace_gl pace_vk pace_baselines pace_compare
                      nlohmann_json::nlohmann_json)
endif()

# Micro-benchmarks (Google Benchmark): build/bin/pace-microbench. Measurements, not tests.
if(PACE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(pace-microbench micro/bench_pipeline.cpp)
  target_link_libraries(pace-microbench PRIVATE pace_pacemark_scene benchmark::benchmark)
endif()
