/// \file
/// The process's resident memory, for the soak and the tests that watch a driver for growth.
#pragma once

#include <cstdint>

namespace pace {

/// VmRSS in KiB (Linux /proc/self/status); 0 where the system does not say.
std::uint64_t resident_memory_kib();
/// VmHWM, the peak of VmRSS, in KiB; 0 where the system does not say.
std::uint64_t peak_resident_memory_kib();
/// Starts the peak over from the current resident memory (Linux: /proc/self/clear_refs); false
/// where the system cannot, and then the peak is the process's since it began.
bool reset_peak_resident_memory();

}  // namespace pace
