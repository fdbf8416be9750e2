# libpace_vk: the Vulkan 1.3 backend, through the loader.
find_package(Vulkan REQUIRED)
pkg_check_modules(glfw3 REQUIRED IMPORTED_TARGET glfw3)

add_library(pace_vk
  src/vk_autoregister.cpp
  src/vk_device.cpp
  src/vk_execute.cpp
  src/vk_instance.cpp
  src/vk_memory.cpp
  src/vk_pipelines.cpp
  src/vk_resources.cpp
  src/vk_window.cpp
)
add_library(pace::vk ALIAS pace_vk)
pace_public_headers(pace_vk ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(pace_vk PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pace_vk PUBLIC pace_device PUBLIC Vulkan::Vulkan PRIVATE pace_shaders pace_window PkgConfig::glfw3)
# An application that links pace::vk gets the backend registered (src/vk_autoregister.cpp).
target_link_options(pace_vk INTERFACE "LINKER:--undefined=pace_vk_autoregistered")
