/// \file
/// The null backend: executes streams by counting them, draws nothing, so the CPU pipeline can be
/// tested and benchmarked without a GPU. It checks nothing itself: make_backend("null") with
/// backend_options::validate puts the validating layer in front of it (validating_backend.hpp),
/// as for every backend.
#pragma once

#include <memory>

#include "pace/device/backend.hpp"

namespace pace {

/// A backend that executes nothing and draws nothing, counting what it is given (for timing the CPU
/// pipeline and for tests).
std::unique_ptr<backend> make_null_backend(const backend_options& options = {});

}  // namespace pace
