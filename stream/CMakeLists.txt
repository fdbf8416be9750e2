# libpace_stream: the command stream — every command once (command_list.inc), the command
# structs, recording and dispatch, the text and binary forms and the hash. Below the backends:
# a stream is plain data any backend executes.
add_library(pace_stream
  src/barrier.cpp
  src/command_io.cpp
  src/command_stream.cpp
)
add_library(pace::stream ALIAS pace_stream)
pace_public_headers(pace_stream ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pace_stream PUBLIC pace_base)
