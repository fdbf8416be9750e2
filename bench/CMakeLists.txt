# The Pacemark scene (shared with the tests) and the pacemark tool.
add_library(pace_pacemark_scene STATIC pacemark/pacemark_scene.cpp)
target_include_directories(pace_pacemark_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/pacemark)
target_link_libraries(pace_pacemark_scene PUBLIC pace_core)

if(PACE_BUILD_BENCH)
  add_executable(pacemark pacemark/main.cpp pacemark/options.cpp pacemark/report.cpp)
  target_link_libraries(pacemark PRIVATE pace_pacemark_scene pace_gl nlohmann_json::nlohmann_json)
endif()
