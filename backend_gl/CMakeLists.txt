# libpace_gl: the OpenGL 4.5 backend. GL entry points are loaded through the context, so only
# the context libraries are linked: OSMesa, EGL and GLFW.
pkg_check_modules(osmesa REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(egl REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(glfw3 REQUIRED IMPORTED_TARGET glfw3)

add_library(pace_gl
  src/gl_api.cpp
  src/gl_autoregister.cpp
  src/gl_device.cpp
  src/gl_execute.cpp
  src/gl_memory_manager.cpp
  src/gl_pipelines.cpp
  src/gl_resources.cpp
  src/gl_timers.cpp
  src/osmesa_context.cpp
  src/egl_context.cpp
  src/glfw_context.cpp
  src/current_context.cpp
)
add_library(pace::gl ALIAS pace_gl)
pace_public_headers(pace_gl ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(pace_gl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pace_gl PUBLIC pace_device PRIVATE pace_shaders pace_window PkgConfig::osmesa PkgConfig::egl PkgConfig::glfw3 ${CMAKE_DL_LIBS})
# An application that links pace::gl gets the backend registered (src/gl_autoregister.cpp).
target_link_options(pace_gl INTERFACE "LINKER:--undefined=pace_gl_autoregistered")
