// The names of the material contexts, as configurations and reports spell them.
#include "pace/frame/material.hpp"

namespace pace {

namespace material_context {
std::optional<std::uint8_t> from_name(std::string_view n) {
    for (std::uint8_t c = 0; c < count; ++c)
        if (name(c) == n) return c;
    return std::nullopt;
}
std::string_view name(std::uint8_t context) {
    switch (context) {
        case world: return "world";
        case shadow: return "shadow";
        default: return "unknown";
    }
}
}  // namespace material_context

}  // namespace pace
