#include "pace/shaders/shader_sources.hpp"


namespace pace {

const shader_source* find_shader(std::string_view name) {
    for (const shader_source& s : shader_sources())
        if (s.name == name) return &s;
    return nullptr;
}

}  // namespace pace
