# libpace_window: how Pace's own windows (the gl backend's glfw context, the vk backend's
# window) share GLFW with the application, which may use it too.
pkg_check_modules(glfw3 REQUIRED IMPORTED_TARGET glfw3)
add_library(pace_window STATIC src/glfw_library.cpp)
add_library(pace::window ALIAS pace_window)
pace_public_headers(pace_window ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pace_window PUBLIC pace_base PRIVATE PkgConfig::glfw3)
