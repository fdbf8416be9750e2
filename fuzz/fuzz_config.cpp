// The renderer configuration parser: any text is a configuration or an error, never a crash,
// and every number it accepts is finite.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "pace/config/renderer_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    auto c = pace::config::parse_renderer_config(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.json");
    if (!c) return 0;
    auto finite = [](auto v) {
        for (int i = 0; i < v.length(); ++i)
            if (!std::isfinite(v[i])) __builtin_trap();
    };
    for (const pace::config::pass_config& p : c->passes) {
        for (const auto& c : {p.clear_color, p.zenith, p.horizon, p.ground, p.color})
            if (c) finite(*c);
        if (p.direction) finite(*p.direction);
        for (auto f : {p.exposure, p.glow_strength, p.glow_threshold, p.glow_step})
            if (f && !std::isfinite(*f)) __builtin_trap();
    }
    return 0;
}
