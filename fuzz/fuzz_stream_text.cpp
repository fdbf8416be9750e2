// The command stream's text parser: what it accepts prints back to text that parses to the same
// stream (the same hash).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "pace/stream/command_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    auto s = pace::parse_text(std::string_view(reinterpret_cast<const char*>(data), size));
    if (!s) return 0;
    auto again = pace::parse_text(pace::to_text(*s));
    if (!again || again->hash() != s->hash()) __builtin_trap();
    return 0;
}
