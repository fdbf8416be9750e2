#include "pace/resident_memory.hpp"

#include <fstream>
#include <string>

namespace pace {

std::uint64_t resident_memory_kib() {
    std::ifstream f("/proc/self/status");
    std::string key;
    while (f >> key) {
        if (key == "VmRSS:") {
            std::uint64_t kib = 0;
            f >> kib;
            return kib;
        }
        f.ignore(4096, '\n');
    }
    return 0;
}

}  // namespace pace
