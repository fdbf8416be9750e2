# libpace_frame: the frame pipeline — renderer, the passes' interface, render queue (cull, key,
# sort, batch, encode), instance sets and LOD, the scene database and GPU culling. Speaks to a
# device only through the backend API.
add_library(pace_frame
  src/bound_state.cpp
  src/bounding_sphere.cpp
  src/camera.cpp
  src/cull_grid.cpp
  src/device_instance_memory.cpp
  src/gpu_culling.cpp
  src/instance.cpp
  src/instance_set.cpp
  src/job_groups.cpp
  src/lod.cpp
  src/material.cpp
  src/radix_sort.cpp
  src/instance_cull.cpp
  src/set_records.cpp
  src/level_pick.cpp
  src/in_order_keys.cpp
  src/render_queue.cpp
  src/renderer.cpp
  src/scene_database.cpp
  src/submission_list.cpp
)
add_library(pace::frame ALIAS pace_frame)
pace_public_headers(pace_frame ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pace_frame PUBLIC pace_device)
