# Pace's examples. Built by Pace's own build (PACE_BUILD_EXAMPLES), or as a project of their
# own against an installed Pace: cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=PREFIX
#   hello          one mesh on every backend, a PNG each
#   custom_shader  the application's own program and parameters, on gl and vk
#   window         the application's GLFW window and GL context, a crowd, resize
#   vulkan_app     the application's Vulkan instance and window surface, a crowd, resize
cmake_minimum_required(VERSION 3.25)
project(pace_examples LANGUAGES CXX)
if(NOT TARGET pace::pace)
  find_package(pace 0.1 CONFIG REQUIRED COMPONENTS pace gl vk)
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(glfw3 REQUIRED IMPORTED_TARGET glfw3)

add_executable(hello hello.cpp)
target_link_libraries(hello PRIVATE pace::pace pace::gl pace::vk)
add_executable(custom_shader custom_shader.cpp)
target_link_libraries(custom_shader PRIVATE pace::pace pace::gl pace::vk)
add_executable(window window.cpp)
target_link_libraries(window PRIVATE pace::pace pace::gl PkgConfig::glfw3)
add_executable(vulkan_app vulkan_app.cpp)
target_link_libraries(vulkan_app PRIVATE pace::pace pace::vk PkgConfig::glfw3)
