# libpace_capture: frames captured whole (every resource alive and the stream) by a layer
# around any backend, written to and read from a folder, and replayed on any backend.
add_library(pace_capture src/capture_io.cpp src/capturing_backend.cpp src/replay.cpp)
add_library(pace::capture ALIAS pace_capture)
pace_public_headers(pace_capture ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pace_capture PUBLIC pace_frame PRIVATE pace_config nlohmann_json::nlohmann_json)
