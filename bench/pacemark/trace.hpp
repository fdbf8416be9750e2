// Chrome trace-event JSON (loads in Perfetto and chrome://tracing): one track per CPU thread
// with the profiler's zones, and a GPU track with each pass's measured time.
#pragma once

#include <string>

#include "measure.hpp"

namespace pace::pacemark {

status write_trace(const measurement& m, const std::string& backend_name, const std::string& path);

}  // namespace pace::pacemark
