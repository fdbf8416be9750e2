/// \file
/// The MPI world a distributed Pace process runs in: MPI started on construction and finished on
/// destruction, this process's rank among size. Only the thread that made it calls MPI
/// (MPI_THREAD_FUNNELED): the render threads never do.
/// 
/// Every exchange between ranks goes through mpi_exchange (mpi_exchange.hpp): point-to-point
/// messages finished by a deadline, so that a rank that stopped answering is named, not waited
/// for.
#pragma once

#include <mpi.h>

#include <memory>

#include "pace/base/result.hpp"

namespace pace {

/// MPI initialised for the process, with this rank and the count of ranks.
class mpi_world {
public:
    /// MPI_Init_thread; an error when MPI cannot start or gives less than MPI_THREAD_FUNNELED.
    static result<std::unique_ptr<mpi_world>> init(int& argc, char**& argv);
    ~mpi_world();
    mpi_world(const mpi_world&) = delete;
    mpi_world& operator=(const mpi_world&) = delete;

    /// This process's rank.
    int rank() const { return rank_; }
    /// Ranks in all.
    int size() const { return size_; }
    /// MPI_COMM_WORLD.
    MPI_Comm comm() const { return MPI_COMM_WORLD; }

    /// Ends every rank of the run now (MPI_Abort): for a peer that no longer answers, where a
    /// clean finish would wait on it forever.
    [[noreturn]] void abort(int code) const;

private:
    mpi_world() = default;
    int rank_ = 0, size_ = 1;
};

}  // namespace pace
