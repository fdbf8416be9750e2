# libpace_device: the backend API (every call once, backend_api.inc), resource descriptions and
# the memory ledger every backend charges them to,
# the registry that makes a backend by name, and the backends that need no graphics API: null,
# the validating layer and the render thread. No graphics-API header is reachable from here.
add_library(pace_device
  src/backend_registry.cpp
  src/buffer.cpp
  src/instance_record.cpp
  src/memory_ledger.cpp
  src/null_backend.cpp
  src/pipeline.cpp
  src/rasterizer_memory.cpp
  src/render_thread.cpp
  src/texture.cpp
  src/validating_backend.cpp
  src/vertex_format.cpp
)
add_library(pace::device ALIAS pace_device)
pace_public_headers(pace_device ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pace_device PUBLIC pace_stream)
