// The null backend: executes streams by checking and counting them, draws nothing. It validates
// every handle a command names (a stale one is an error), so the CPU pipeline can be tested and
// benchmarked without a GPU.
#pragma once

#include <memory>

#include "pace/backend.hpp"

namespace pace {

std::unique_ptr<backend> make_null_backend(const backend_options& options = {});

}  // namespace pace
