#include "pace/distributed/mpi_world.hpp"

#include <cstdlib>
#include <string>

namespace pace {

result<std::unique_ptr<mpi_world>> mpi_world::init(int& argc, char**& argv) {
    int provided = 0;
    if (MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
        return make_error(log_code::device_creation_failed, "MPI: MPI_Init_thread failed");
    std::unique_ptr<mpi_world> w(new mpi_world());
    if (provided < MPI_THREAD_FUNNELED)
        return make_error(log_code::unsupported, "MPI: the library gives thread level " + std::to_string(provided) +
                                                     ", below MPI_THREAD_FUNNELED");
    // Errors come back as codes (mpi_exchange names them), not as the default abort.
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    MPI_Comm_rank(MPI_COMM_WORLD, &w->rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &w->size_);
    return w;
}

mpi_world::~mpi_world() { MPI_Finalize(); }

void mpi_world::abort(int code) const {
    MPI_Abort(MPI_COMM_WORLD, code);
    std::abort();  // MPI_Abort does not return; should it, nothing here may go on
}

}  // namespace pace
