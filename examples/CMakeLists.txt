# Pace's examples. Built by Pace's own build (PACE_BUILD_EXAMPLES), or as a project of their
# own against an installed Pace: cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=PREFIX
cmake_minimum_required(VERSION 3.25)
project(pace_examples LANGUAGES CXX)
if(NOT TARGET pace::pace)
  find_package(pace 0.1 CONFIG REQUIRED)
endif()

add_executable(hello hello.cpp)
target_link_libraries(hello PRIVATE pace::pace pace::gl pace::vk)
