# The library's command-line tools: pace-compare (two images, as the conformance suite compares
# them), pace-replay (a captured frame on any backend) and pace-conformance (the conformance
# suite's runner; built with the tests it shares).
add_executable(pace-compare pace_compare.cpp)
target_link_libraries(pace-compare PRIVATE pace_compare)

if(TARGET pace_conformance)
  add_executable(pace-conformance pace_conformance.cpp)
  target_link_libraries(pace-conformance PRIVATE pace_conformance)
endif()

add_executable(pace-replay pace_replay.cpp)
target_link_libraries(pace-replay PRIVATE pace_capture pace_gl pace_vk pace_compare)

add_executable(pace-character pace_character.cpp)
target_link_libraries(pace-character PRIVATE pace_scenes pace_assets)

# docs/results.md from docs/results/ (./pace.sh results).
add_executable(pace-results pace_results.cpp)
target_link_libraries(pace-results PRIVATE nlohmann_json::nlohmann_json)

# docs/programs.md: the built-in programs' contracts, from their reflection.
add_executable(pace-programs pace_programs.cpp)
target_link_libraries(pace-programs PRIVATE pace_shaders)
