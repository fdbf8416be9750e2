#include "pace/base/resident_memory.hpp"

#include <fstream>
#include <string>

namespace pace {

namespace {

std::uint64_t status_field_kib(const std::string& name) {
    std::ifstream f("/proc/self/status");
    std::string key;
    while (f >> key) {
        if (key == name) {
            std::uint64_t kib = 0;
            f >> kib;
            return kib;
        }
        f.ignore(4096, '\n');
    }
    return 0;
}

}  // namespace

std::uint64_t resident_memory_kib() { return status_field_kib("VmRSS:"); }
std::uint64_t peak_resident_memory_kib() { return status_field_kib("VmHWM:"); }

bool reset_peak_resident_memory() {
    std::ofstream f("/proc/self/clear_refs");
    f << "5";  // 5: reset the peak resident set size to the current one
    f.flush();
    return bool(f);
}

}  // namespace pace
