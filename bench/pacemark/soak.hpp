// pacemark --soak: a long run that watches for growth. It renders through the validating layer,
// samples the process's resident memory and the layer's live object counts as it goes, and
// judges the run after its warm-up (the first tenth): memory within 2%, object counts constant.
#pragma once

#include "options.hpp"

namespace pace::pacemark {

// 0 when nothing grew, 1 when something did or the run failed.
int run_soak(const options& o);

}  // namespace pace::pacemark
