// The names of a barrier's access bits, for dumps and messages.
#include "pace/stream/barrier.hpp"

namespace pace {

std::string access::to_string(std::uint32_t bits) {
    static constexpr const char* names[] = {"compute_read", "compute_write", "indirect", "vertex_input", "graphics_read",
                                            "transfer", "host_read"};
    std::string out;
    auto add = [&](std::string_view name) {
        if (!out.empty()) out.push_back('|');
        out.append(name);
    };
    for (std::uint32_t i = 0; i < std::size(names); ++i)
        if (bits & (1u << i)) add(names[i]);
    if (bits & ~all) add("unknown");
    return out.empty() ? "none" : out;
}

}  // namespace pace
