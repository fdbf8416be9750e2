/// \file
/// Point-to-point messages between ranks, finished by a deadline. Collectives of MPI cannot say
/// which rank is late; a set of sends and receives can: on timeout the error names every rank
/// whose message has not arrived or has not been taken, and what it was for.
/// 
/// Waiting polls (MPI_Testall) with short sleeps rather than blocking in MPI_Waitall: the ranks
/// of a machine share its cores with their render threads, and a spinning wait would take one.
#pragma once

#include <mpi.h>

#include <chrono>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "pace/base/result.hpp"

namespace pace {

/// Point-to-point messages between ranks, each finished by a deadline that names the late rank.
class mpi_exchange {
public:
    using clock = std::chrono::steady_clock;  ///< The clock deadlines are kept by.

    /// Messages over `comm`, each finished within `timeout`.
    mpi_exchange(MPI_Comm comm, std::chrono::milliseconds timeout) : comm_(comm), timeout_(timeout) {}

    /// Posts a send or a receive of `bytes` (at most 2^31 - 1 each); nothing waits until wait().
    status send(const void* data, std::size_t bytes, int to, int tag) {
        return post(const_cast<void*>(data), bytes, to, tag, true);  // MPI_Isend only reads it
    }
    /// Posts a receive of `bytes` from rank `from`; nothing waits until wait().
    status receive(void* data, std::size_t bytes, int from, int tag) { return post(data, bytes, from, tag, false); }
    /// Posts a send of a span's bytes.
    template <class T>
    status send(std::span<const T> data, int to, int tag) { return send(data.data(), data.size_bytes(), to, tag); }
    /// Posts a receive into a span's bytes.
    template <class T>
    status receive(std::span<T> data, int from, int tag) { return receive(data.data(), data.size_bytes(), from, tag); }

    /// Every posted message finished, or by the timeout a timed_out error: "<what>: no answer
    /// from rank 2 within 5 s (receive)" naming each late rank. The posted set is empty after.
    status wait(std::string_view what);

    /// What the finished messages carried since the last reset.
    std::uint64_t bytes_sent() const { return sent_; }
    /// Bytes received since the last reset.
    std::uint64_t bytes_received() const { return received_; }
    /// Starts the counts afresh.
    void reset_counts() { sent_ = received_ = 0; }
    /// How long wait() waits.
    std::chrono::milliseconds timeout() const { return timeout_; }
    /// Sets how long wait() waits.
    void set_timeout(std::chrono::milliseconds timeout) { timeout_ = timeout; }
    /// The communicator.
    MPI_Comm comm() const { return comm_; }

private:
    status post(void* data, std::size_t bytes, int peer, int tag, bool is_send);
    struct posted {
        int peer{};
        bool is_send{};
        std::size_t bytes{};
    };
    MPI_Comm comm_;
    std::chrono::milliseconds timeout_;
    std::vector<MPI_Request> requests_;
    std::vector<posted> posted_;
    std::uint64_t sent_ = 0, received_ = 0;
};

}  // namespace pace

namespace pace {

/// A message tag for one frame's step: `kind` (0 to 31) of frame `frame` (modulo 1024), so that
/// no message of one frame is taken for the next's. 1024 * 32 - 1 is MPI's least tag bound.
constexpr int frame_tag(std::uint64_t frame, int kind) { return int(frame % 1024) * 32 + kind; }

}  // namespace pace
