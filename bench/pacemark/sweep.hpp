// pacemark --sweep: one measurement per point (instances or threads), with a progress bar, and
// the results as JSON, CSV and an SVG plot side by side.
#pragma once

#include <string>

#include "options.hpp"

namespace pace::pacemark {

int run_sweep(const options& o, const std::string& command_line);

}  // namespace pace::pacemark
