# libpace_config: the renderer configuration file (JSON): targets and passes, parsed with
# nlohmann-json, every error naming the key or value and its line.
add_library(pace_config src/renderer_config.cpp src/json_lines.cpp)
add_library(pace::config ALIAS pace_config)
pace_public_headers(pace_config ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pace_config PUBLIC pace_frame PRIVATE nlohmann_json::nlohmann_json)
