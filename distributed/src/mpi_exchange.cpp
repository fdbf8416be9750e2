#include "pace/distributed/mpi_exchange.hpp"

#include <algorithm>
#include <climits>
#include <cstdio>
#include <map>
#include <thread>

namespace pace {

namespace {

std::string mpi_message(int code) {
    char text[MPI_MAX_ERROR_STRING];
    int length = 0;
    if (MPI_Error_string(code, text, &length) != MPI_SUCCESS) return "MPI error " + std::to_string(code);
    return std::string(text, std::size_t(length));
}

}  // namespace

status mpi_exchange::post(void* data, std::size_t bytes, int peer, int tag, bool is_send) {
    const char* way = is_send ? "to" : "from";
    if (bytes > std::size_t(INT_MAX))
        return make_error(log_code::input_too_large, "MPI: a message of " + std::to_string(bytes) + " bytes " + way + " rank " +
                                                         std::to_string(peer) + " (at most 2^31 - 1)");
    MPI_Request r = MPI_REQUEST_NULL;
    const int e = is_send ? MPI_Isend(data, int(bytes), MPI_BYTE, peer, tag, comm_, &r)
                          : MPI_Irecv(data, int(bytes), MPI_BYTE, peer, tag, comm_, &r);
    if (e != MPI_SUCCESS)
        return make_error(log_code::io_error, std::string("MPI: ") + (is_send ? "send" : "receive") + " " + way + " rank " +
                                                  std::to_string(peer) + ": " + mpi_message(e));
    requests_.push_back(r);
    posted_.push_back({peer, is_send, bytes});
    return {};
}

status mpi_exchange::wait(std::string_view what) {
    const auto deadline = clock::now() + timeout_;
    std::size_t open = requests_.size();
    std::vector<int> finished(requests_.size());
    std::vector<MPI_Status> statuses(requests_.size());
    status outcome;
    while (open > 0) {
        int count = 0;
        if (int e = MPI_Testsome(int(requests_.size()), requests_.data(), &count, finished.data(), statuses.data());
            e != MPI_SUCCESS) {
            outcome = make_error(log_code::io_error, std::string(what) + ": " + mpi_message(e));
            break;
        }
        if (count == MPI_UNDEFINED) break;
        for (int i = 0; i < count; ++i) {
            const posted& p = posted_[std::size_t(finished[std::size_t(i)])];
            if (p.is_send) {
                sent_ += p.bytes;
            } else {
                int got = 0;
                MPI_Get_count(&statuses[std::size_t(i)], MPI_BYTE, &got);
                received_ += std::uint64_t(got);
                if (std::size_t(got) != p.bytes && outcome)
                    outcome = make_error(log_code::io_error, std::string(what) + ": rank " + std::to_string(p.peer) + " sent " +
                                                                 std::to_string(got) + " bytes, " + std::to_string(p.bytes) +
                                                                 " expected");
            }
        }
        open -= std::size_t(count);
        if (open == 0) break;
        if (clock::now() > deadline) {
            // Name each rank still owed a message, once, and what is owed.
            std::map<int, std::string> late;
            for (std::size_t i = 0; i < requests_.size(); ++i)
                if (requests_[i] != MPI_REQUEST_NULL) {
                    std::string& kinds = late[posted_[i].peer];
                    const char* kind = posted_[i].is_send ? "send" : "receive";
                    if (kinds.find(kind) == std::string::npos) kinds += kinds.empty() ? kind : std::string(", ") + kind;
                }
            std::string names;
            for (const auto& [peer, kinds] : late)
                names += (names.empty() ? "rank " : ", rank ") + std::to_string(peer) + " (" + kinds + ")";
            char seconds[32];
            std::snprintf(seconds, sizeof seconds, "%.1f", std::chrono::duration<double>(timeout_).count());
            outcome = make_error(log_code::timed_out,
                                 std::string(what) + ": no answer within " + seconds + " s from " + names);
            // The late messages are abandoned: a timeout ends the run (mpi_world::abort).
            break;
        }
        if (count == 0) std::this_thread::sleep_for(std::chrono::microseconds(20));
    }
    requests_.clear();
    posted_.clear();
    return outcome;
}

}  // namespace pace
