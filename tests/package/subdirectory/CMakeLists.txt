# An application that adds Pace as a subdirectory and compiles its own code with warnings on:
# its own warning must stay a warning (Pace's -Werror is Pace's), and Pace must not build its
# tests, benchmarks or tools here. PACE_SOURCE_DIR: Pace's source tree.
cmake_minimum_required(VERSION 3.25)
project(pace_subdirectory_app LANGUAGES CXX)
add_subdirectory(${PACE_SOURCE_DIR} pace)
foreach(t pace_unit_tests pacemark pace-compare)
  if(TARGET ${t})
    message(FATAL_ERROR "Pace built '${t}' inside an application's project")
  endif()
endforeach()
add_executable(app app.cpp)
target_compile_options(app PRIVATE -Wall -Wextra)
target_link_libraries(app PRIVATE pace::pace pace::gl)
