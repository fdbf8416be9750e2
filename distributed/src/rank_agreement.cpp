#include "pace/distributed/rank_agreement.hpp"

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

namespace pace {

namespace {

// One rank's word for a step: its log code (ok = 0) and the start of its error.
struct rank_word {
    std::int32_t code = 0;
    char text[252] = {};
};

}  // namespace

status agree(mpi_exchange& exchange, int rank, int size, const status& mine, std::string_view step, int tag) {
    rank_word out;
    if (!mine) {
        out.code = std::int32_t(mine.err().code);
        const std::string& m = mine.err().message;
        std::memcpy(out.text, m.data(), std::min(m.size(), sizeof out.text - 1));
    }
    std::vector<rank_word> in(static_cast<std::size_t>(size));
    for (int p = 0; p < size; ++p) {
        if (p == rank) continue;
        if (status s = exchange.receive(&in[std::size_t(p)], sizeof(rank_word), p, tag); !s) return s;
        if (status s = exchange.send(&out, sizeof(rank_word), p, tag); !s) return s;
    }
    if (status s = exchange.wait(step); !s) return s;
    in[std::size_t(rank)] = out;
    for (int p = 0; p < size; ++p) {
        const rank_word& w = in[std::size_t(p)];
        if (w.code == 0) continue;
        if (p == rank) return make_error(mine.err().code, "rank " + std::to_string(p) + ": " + mine.err().message);
        return make_error(log_code::peer_failed,
                          "rank " + std::to_string(p) + ": " + std::string(w.text, strnlen(w.text, sizeof w.text)));
    }
    return {};
}

}  // namespace pace
