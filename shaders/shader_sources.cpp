#include "pace/shader_sources.hpp"

namespace pace {

const shader_source* find_shader(std::string_view name) {
    for (const shader_source& s : shader_sources())
        if (s.name == name) return &s;
    return nullptr;
}

const spirv_module* find_spirv(std::string_view name) {
    for (const spirv_module& m : spirv_modules())
        if (m.name == name) return &m;
    return nullptr;
}

}  // namespace pace
