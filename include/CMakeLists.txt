# pace::pace: the one include (<pace/pace.hpp>) and the libraries behind it — core, the passes,
# the configuration file and the importers. A backend is linked beside it (pace::gl, pace::vk).
add_library(pace_pace INTERFACE)
add_library(pace::pace ALIAS pace_pace)
pace_public_headers(pace_pace ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pace_pace INTERFACE pace_frame pace_composite pace_passes pace_config pace_assets)
