// The process's resident memory, for the soak and the tests that watch a driver for growth.
#pragma once

#include <cstdint>

namespace pace {

// VmRSS in KiB (Linux /proc/self/status); 0 where the system does not say.
std::uint64_t resident_memory_kib();

}  // namespace pace
