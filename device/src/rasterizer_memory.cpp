#include "pace/device/rasterizer_memory.hpp"

#if __has_include(<malloc.h>)
#include <malloc.h>
#endif

namespace pace {
namespace {
constexpr int trim_threshold = 64 << 20;  // bytes
}  // namespace

bool is_software_rasterizer(std::string_view device_name) {
    for (std::string_view name : {"llvmpipe", "lavapipe", "softpipe"})
        if (device_name.find(name) != std::string_view::npos) return true;
    return false;
}

bool keep_rasterizer_memory(std::string_view device_name) {
#if defined(__GLIBC__) && defined(M_TRIM_THRESHOLD)
    if (!is_software_rasterizer(device_name)) return false;
    // Setting the threshold also fixes glibc's mmap threshold at its default (it no longer
    // grows with what is freed); the rasterizers' large blocks come from their heaps' tops,
    // which is what the threshold keeps.
    static const bool raised = mallopt(M_TRIM_THRESHOLD, trim_threshold) == 1;
    return raised;
#else
    (void)device_name;
    return false;
#endif
}

}  // namespace pace
