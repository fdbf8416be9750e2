# libpace_base: what every room speaks — results and the log, generation-checked handles, the
# math types, bounded file reads, memory budgets and checked arithmetic, RGBA8 images, the
# profiler's stages, TBB helpers and small allocators. It knows no command, no backend and no frame.
add_library(pace_base
  src/budget.cpp
  src/file_io.cpp
  src/first_fit.cpp
  src/image.cpp
  src/log.cpp
  src/profiler.cpp
  src/resident_memory.cpp
)
add_library(pace::base ALIAS pace_base)
pace_public_headers(pace_base ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pace_base PUBLIC glm::glm TBB::tbb PRIVATE PkgConfig::stb)
# C++20 for every library and for what links them, in-tree or installed.
target_compile_features(pace_base PUBLIC cxx_std_20)
