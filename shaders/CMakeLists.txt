# The GLSL programs: each file is expanded (pace.glsl spliced in) and checked by glslang for
# OpenGL and for Vulkan 1.3, so a shader error fails the build. The expanded sources (and
# pace.glsl itself, for applications' programs) are embedded into libpace_shaders, whose
# program compiler (glslang as a library) turns every program into SPIR-V and reflects it at
# run time: built-in programs take the path applications' programs take.
find_package(Threads REQUIRED)  # glslang's targets link it
find_package(glslang CONFIG REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

set(PACE_SHADER_FILES flat_color.vert flat_color.frag textured.vert textured.frag lambert.vert lambert.frag
                      hud.vert hud.frag sky.vert sky.frag depth_only.vert depth_only.frag
                      shadowed.vert shadowed.frag post.vert post.frag impostor.vert impostor.frag
                      impostor_normal.vert impostor_normal.frag
                      skinned_lambert.vert skinned_textured.vert skinned_depth_only.vert skinned_flat_color.vert
                      pbr.vert pbr.frag skinned_pbr.vert impostor_pbr.vert impostor_pbr.frag impostor_surface.vert impostor_surface.frag impostor_pbr_normal.vert impostor_pbr_normal.frag
                      composite.vert composite.frag
                      gpu_cull.comp gpu_sort.comp gpu_depth_pyramid.comp)
set(expanded_dir ${CMAKE_CURRENT_BINARY_DIR}/expanded)
set(layout ${PROJECT_SOURCE_DIR}/device/include/pace/device/instance_layout.h)
set(arrays ${PROJECT_SOURCE_DIR}/frame/include/pace/frame/instance_arrays.h)
set(cull_layout ${PROJECT_SOURCE_DIR}/frame/src/gpu_cull_layout.h)
set(expanded)
set(stamps)
foreach(name ${PACE_SHADER_FILES})
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/${name})
  set(out ${expanded_dir}/${name})
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DIN=${src} -DOUT=${out} -DLAYOUT=${layout} -DARRAYS=${arrays} -DCULL_LAYOUT=${cull_layout}
            -P ${PROJECT_SOURCE_DIR}/cmake/expand_shader.cmake
    DEPENDS ${src} ${CMAKE_CURRENT_SOURCE_DIR}/pace.glsl ${layout} ${arrays} ${cull_layout} ${PROJECT_SOURCE_DIR}/cmake/expand_shader.cmake
    COMMENT "Expanding shader ${name}" VERBATIM)
  add_custom_command(OUTPUT ${out}.gl.ok
    COMMAND ${GLSLANG_VALIDATOR} ${out}
    COMMAND ${CMAKE_COMMAND} -E touch ${out}.gl.ok
    DEPENDS ${out}
    COMMENT "Validating shader ${name} for OpenGL" VERBATIM)
  add_custom_command(OUTPUT ${out}.vk.ok
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.3 -o ${out}.spv ${out}
    COMMAND ${CMAKE_COMMAND} -E touch ${out}.vk.ok
    DEPENDS ${out}
    COMMENT "Checking shader ${name} for Vulkan 1.3" VERBATIM)
  list(APPEND expanded ${out})
  list(APPEND stamps ${out}.gl.ok ${out}.vk.ok)
endforeach()
set(common ${expanded_dir}/pace.glsl)
add_custom_command(OUTPUT ${common}
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/pace.glsl -DOUT=${common} -DLAYOUT=${layout} -DCOMMON=1
          -P ${PROJECT_SOURCE_DIR}/cmake/expand_shader.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pace.glsl ${layout} ${PROJECT_SOURCE_DIR}/cmake/expand_shader.cmake
  COMMENT "Expanding pace.glsl" VERBATIM)
list(APPEND expanded ${common})
set(embedded_names ${PACE_SHADER_FILES} pace.glsl)

set(embedded ${CMAKE_CURRENT_BINARY_DIR}/shader_sources_embedded.cpp)
add_custom_command(OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DOUT=${embedded} "-DSOURCES=${expanded}" "-DNAMES=${embedded_names}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${expanded} ${stamps} ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding shaders" VERBATIM)

add_library(pace_shaders STATIC src/shader_sources.cpp src/program_compiler.cpp ${embedded})
target_link_libraries(pace_shaders PUBLIC pace_device PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)
# glslang is built without RTTI: UBSan's vptr check would need its classes' typeinfo.
set_source_files_properties(src/program_compiler.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
add_library(pace::shaders ALIAS pace_shaders)
pace_public_headers(pace_shaders ${CMAKE_CURRENT_SOURCE_DIR}/include)
