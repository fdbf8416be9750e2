# libpace_scenes: the Pacemark scenes, shared by pacemark, the tests and the micro-benchmarks —
# the grid of boxes (docs/design.md) and the showcase (a configured, layered frame), and the
# showcase's live controls (configuration reload, keys in a window).
pkg_check_modules(glfw3 REQUIRED IMPORTED_TARGET glfw3)
add_library(pace_scenes STATIC src/asset_view.cpp src/crowd.cpp src/crowd_controls.cpp src/crowd_walkers.cpp src/figure.cpp src/pacemark_scene.cpp src/pacemark_part.cpp src/showcase.cpp
            src/showcase_controls.cpp)
add_library(pace::scenes ALIAS pace_scenes)
target_include_directories(pace_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pace_scenes PUBLIC pace_frame pace_passes pace_assets pace_config PRIVATE PkgConfig::glfw3)
