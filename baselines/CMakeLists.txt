# libpace_baselines: the hand-written loops Pace is measured against (pacemark's `baseline`
# rows) and checked against (the backend tests): raw GL through the GL backend's public loader
# and context providers, raw Vulkan through the loader; no renderer. The Vulkan shaders become
# SPIR-V headers at build time.
find_package(Vulkan REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
set(baseline_spirv_dir ${CMAKE_CURRENT_BINARY_DIR}/spirv)
set(baseline_spirv)
foreach(name vk_ideal.vert vk_naive.vert vk_flat.frag)
  string(REPLACE "." "_" var ${name})
  add_custom_command(OUTPUT ${baseline_spirv_dir}/${name}.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${baseline_spirv_dir}
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.3 --vn ${var} -o ${baseline_spirv_dir}/${name}.h
            ${CMAKE_CURRENT_SOURCE_DIR}/shaders/${name}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/${name}
    COMMENT "Compiling baseline shader ${name} to SPIR-V" VERBATIM)
  list(APPEND baseline_spirv ${baseline_spirv_dir}/${name}.h)
endforeach()
add_library(pace_baselines STATIC baseline.cpp gl_baseline.cpp vk_baseline.cpp ${baseline_spirv})
target_include_directories(pace_baselines PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${baseline_spirv_dir})
target_link_libraries(pace_baselines PUBLIC pace_frame PRIVATE pace_gl pace_scenes Vulkan::Vulkan)
