// mpirun -np N pacemark --distributed sort-last|sort-first: the Pacemark grid (or the crowd
// scene) drawn by N processes, each rank its share of the scene on a backend of its own
// (scene_config::share, as the devices of one process share it), composited on rank 0 over MPI
// (mpi_compositor: binary swap or direct send, or tiles gathered). Frames are pipelined: a rank's
// device draws frame N + 1 while the rank composites frame N. Rank 0 also draws the whole scene
// alone, in blocks of frames alternating with the distributed ones, for the ratio and the image
// the composited frame must equal. Every exchange has a deadline: a rank that fails says so to
// all (every rank ends naming it), one that stops answering is named by the ranks it owes.
#pragma once

#include "options.hpp"

namespace pace::pacemark {

int run_distributed(const options& o, int& argc, char**& argv);

}  // namespace pace::pacemark
