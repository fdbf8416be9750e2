/// \file
/// Every rank's status for one step, known to every rank: a rank that failed (its backend could
/// not be made, its frame could not be drawn) says so to all, and every rank ends with a message
/// that names it, rather than the others waiting on pixels that never come.
#pragma once

#include <cstdint>
#include <string_view>

#include "pace/distributed/mpi_exchange.hpp"

namespace pace {

/// Sends this rank's status for `step` to every other rank and receives theirs (each message a
/// code and the start of the error's text). Ok when every rank is; else a peer_failed error
/// "rank K: <its message>" for the lowest failed rank (this rank's own error when it is the
/// lowest), or the timed_out error naming the ranks that did not answer.
status agree(mpi_exchange& exchange, int rank, int size, const status& mine, std::string_view step, int tag);

}  // namespace pace
