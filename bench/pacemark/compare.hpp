// pacemark's baseline modes: a hand-written GL loop alone (--mode ideal|naive), or all three
// modes interleaved in one process (--compare).
#pragma once

#include "options.hpp"

namespace pace::pacemark {

int run_baseline(const options& o);
int run_compare(const options& o);
// --backend a,b,...: the default scene on each backend, frames interleaved in one process.
int run_backends(const options& o);
// --pipeline serial,threaded: both pipelines on one backend, in alternating blocks of frames.
int run_pipelines(const options& o);

}  // namespace pace::pacemark
