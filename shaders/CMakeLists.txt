# The GLSL programs: each file is expanded (pace.glsl spliced in), validated by glslang for
# OpenGL and compiled to SPIR-V for Vulkan 1.3, so a shader error fails the build; both forms
# are embedded into libpace_shaders.
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

set(PACE_SHADER_FILES flat_color.vert flat_color.frag textured.vert textured.frag lambert.vert lambert.frag
                      hud.vert hud.frag sky.vert sky.frag depth_only.vert depth_only.frag
                      shadowed.vert shadowed.frag post.vert post.frag impostor.vert impostor.frag
                      impostor_normal.vert impostor_normal.frag)
set(expanded_dir ${CMAKE_CURRENT_BINARY_DIR}/expanded)
set(layout ${PROJECT_SOURCE_DIR}/core/include/pace/instance_layout.h)
set(expanded)
set(stamps)
foreach(name ${PACE_SHADER_FILES})
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/${name})
  set(out ${expanded_dir}/${name})
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DIN=${src} -DOUT=${out} -DLAYOUT=${layout} -P ${PROJECT_SOURCE_DIR}/cmake/expand_shader.cmake
    DEPENDS ${src} ${CMAKE_CURRENT_SOURCE_DIR}/pace.glsl ${layout} ${PROJECT_SOURCE_DIR}/cmake/expand_shader.cmake
    COMMENT "Expanding shader ${name}" VERBATIM)
  add_custom_command(OUTPUT ${out}.gl.ok
    COMMAND ${GLSLANG_VALIDATOR} ${out}
    COMMAND ${CMAKE_COMMAND} -E touch ${out}.gl.ok
    DEPENDS ${out}
    COMMENT "Validating shader ${name} for OpenGL" VERBATIM)
  add_custom_command(OUTPUT ${out}.spv
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.3 -o ${out}.spv ${out}
    DEPENDS ${out}
    COMMENT "Compiling shader ${name} to SPIR-V for Vulkan 1.3" VERBATIM)
  list(APPEND expanded ${out})
  list(APPEND stamps ${out}.gl.ok)
  list(APPEND spirv ${out}.spv)
endforeach()

set(embedded_spirv ${CMAKE_CURRENT_BINARY_DIR}/spirv_embedded.cpp)
add_custom_command(OUTPUT ${embedded_spirv}
  COMMAND ${CMAKE_COMMAND} -DOUT=${embedded_spirv} "-DSOURCES=${spirv}" "-DNAMES=${PACE_SHADER_FILES}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_spirv.cmake
  DEPENDS ${spirv} ${PROJECT_SOURCE_DIR}/cmake/embed_spirv.cmake
  COMMENT "Embedding SPIR-V" VERBATIM)

set(embedded ${CMAKE_CURRENT_BINARY_DIR}/shader_sources_embedded.cpp)
add_custom_command(OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DOUT=${embedded} "-DSOURCES=${expanded}" "-DNAMES=${PACE_SHADER_FILES}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${expanded} ${stamps} ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding shaders" VERBATIM)

add_library(pace_shaders STATIC shader_sources.cpp ${embedded} ${embedded_spirv})
pace_public_headers(pace_shaders ${CMAKE_CURRENT_SOURCE_DIR}/include)
