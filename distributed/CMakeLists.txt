# libpace_distributed: frames composited across processes over MPI (sort-last binary swap or
# direct send, sort-first tiles), every exchange finished by a deadline. Built when CMake finds
# MPI (Debian: libopenmpi-dev); everything else builds without it.
add_library(pace_distributed
  src/mpi_compositor.cpp
  src/mpi_exchange.cpp
  src/mpi_world.cpp
  src/rank_agreement.cpp
)
add_library(pace::distributed ALIAS pace_distributed)
target_include_directories(pace_distributed PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pace_distributed PUBLIC pace_composite MPI::MPI_CXX)
