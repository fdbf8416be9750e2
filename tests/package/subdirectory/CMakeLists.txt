# An application that adds Pace as a subdirectory, built with whatever build type and compiler
# check.sh gives it (none, Debug, clang): its own warning must stay a warning (Pace's
# warnings-as-errors are Pace's own), its strict code (-Wall -Wextra -Werror, Pace's descriptors
# filled the guide's way) must build, and Pace must not build its tests, benchmarks or tools here.
# PACE_SOURCE_DIR: Pace's source tree.
cmake_minimum_required(VERSION 3.25)
project(pace_subdirectory_app LANGUAGES CXX)
add_subdirectory(${PACE_SOURCE_DIR} pace)
foreach(t pace_unit_tests pacemark pace-compare)
  if(TARGET ${t})
    message(FATAL_ERROR "Pace built '${t}' inside an application's project")
  endif()
endforeach()
foreach(t pace::pace pace::gl pace::vk pace::shaders pace::window pace::base pace::frame)
  if(NOT TARGET ${t})
    message(FATAL_ERROR "Pace as a subdirectory has no ${t}, which the installed package has")
  endif()
endforeach()
add_executable(app app.cpp)
target_compile_options(app PRIVATE -Wall -Wextra)
target_link_libraries(app PRIVATE pace::pace pace::gl)
add_executable(strict strict.cpp)
target_compile_options(strict PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(strict PRIVATE pace::pace)
