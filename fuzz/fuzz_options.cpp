// pacemark's command line, the sweep flags among it: the input, split at NULs, is the argument
// list; any list parses or is refused with a message, never a crash, and what parses is inside
// the limits the options promise.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "../bench/pacemark/options.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::string> args(1);
    for (std::size_t i = 0; i < size && args.size() < 64; ++i) {
        if (data[i] == 0) args.emplace_back();
        else args.back() += char(data[i]);
    }
    const pace::pacemark::parse_outcome parsed = pace::pacemark::parse_options(args);
    if (!parsed.opts) {
        if (parsed.error.empty()) __builtin_trap();  // a refusal says why
        return 0;
    }
    const pace::pacemark::options& o = *parsed.opts;
    if (o.sweep_values.size() > 4096) __builtin_trap();
    for (std::uint32_t v : o.sweep_values)
        if (v == 0) __builtin_trap();
    if (o.width == 0 || o.height == 0 || o.width > 8192 || o.height > 8192) __builtin_trap();
    return 0;
}
