# libpace_passes: the render passes a frame is built from (default, clear, sky box, overlay/HUD,
# shadow map, post-process, debug bounds) on top of core's render_pass interface, and the factory
# that makes a renderer configuration's targets and passes.
add_library(pace_passes
  src/clear_pass.cpp
  src/debug_bounds_pass.cpp
  src/default_pass.cpp
  src/overlay_pass.cpp
  src/pass_factory.cpp
  src/pass_drawable.cpp
  src/post_process_pass.cpp
  src/composite_pass.cpp
  src/shadow_map_pass.cpp
  src/sky_box_pass.cpp
)
add_library(pace::passes ALIAS pace_passes)
pace_public_headers(pace_passes ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pace_passes PUBLIC pace_composite pace_config PRIVATE PkgConfig::stb)
