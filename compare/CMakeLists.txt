# libpace_compare: image differences and tolerances, shared by the conformance suite and the
# pace-compare tool.
add_library(pace_compare src/image_diff.cpp)
add_library(pace::compare ALIAS pace_compare)
pace_public_headers(pace_compare ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pace_compare PUBLIC pace_base PRIVATE nlohmann_json::nlohmann_json)

