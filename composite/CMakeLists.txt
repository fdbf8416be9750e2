# libpace_composite: frames put together from several devices — depth and tile compositing on
# the CPU, and several devices in one process (sort-last or sort-first). The composite pass on a
# device is in passes/; several processes are in distributed/.
add_library(pace_composite
  src/composite.cpp
  src/multi_device.cpp
)
add_library(pace::composite ALIAS pace_composite)
pace_public_headers(pace_composite ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pace_composite PUBLIC pace_frame)
