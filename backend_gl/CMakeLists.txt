# libpace_gl: the OpenGL 4.5 backend. GL entry points are loaded through the context, so only
# the context libraries are linked: OSMesa, EGL and GLFW.
pkg_check_modules(osmesa REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(egl REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(glfw3 REQUIRED IMPORTED_TARGET glfw3)

add_library(pace_gl
  src/gl_api.cpp
  src/gl_device.cpp
  src/gl_execute.cpp
  src/gl_memory_manager.cpp
  src/gl_pipelines.cpp
  src/gl_resources.cpp
  src/gl_timers.cpp
  src/osmesa_context.cpp
  src/egl_context.cpp
  src/glfw_context.cpp
)
add_library(pace::gl ALIAS pace_gl)
target_include_directories(pace_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pace_gl PUBLIC pace_core PRIVATE pace_shaders PkgConfig::osmesa PkgConfig::egl PkgConfig::glfw3)
