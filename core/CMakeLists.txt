# libpace_core: the renderer, its data structures, the command stream and the null backend.
# No graphics-API header is reachable from here.
add_library(pace_core
  src/backend_registry.cpp
  src/bound_state.cpp
  src/bounding_sphere.cpp
  src/buffer.cpp
  src/camera.cpp
  src/command_io.cpp
  src/command_stream.cpp
  src/cull_grid.cpp
  src/file_io.cpp
  src/first_fit.cpp
  src/image.cpp
  src/instance.cpp
  src/instance_record.cpp
  src/instance_set.cpp
  src/device_instance_memory.cpp
  src/composite.cpp
  src/multi_device.cpp
  src/job_groups.cpp
  src/lod.cpp
  src/log.cpp
  src/names.cpp
  src/null_backend.cpp
  src/pipeline.cpp
  src/profiler.cpp
  src/radix_sort.cpp
  src/gpu_culling.cpp
  src/render_queue.cpp
  src/render_thread.cpp
  src/resident_memory.cpp
  src/renderer.cpp
  src/scene_database.cpp
  src/submission_list.cpp
  src/validating_backend.cpp
  src/vertex_format.cpp
)
add_library(pace::core ALIAS pace_core)
pace_public_headers(pace_core ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(pace_core PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
target_link_libraries(pace_core
  PUBLIC glm::glm TBB::tbb
  PRIVATE PkgConfig::stb)
target_compile_features(pace_core PUBLIC cxx_std_20)
set_target_properties(pace_core PROPERTIES OUTPUT_NAME pace_core)
