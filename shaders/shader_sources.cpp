#include "pace/shader_sources.hpp"

#include <algorithm>
#include <utility>
#include <vector>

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

std::uint64_t spirv_input_locations(const spirv_module& module) {
    // SPIR-V: a five-word header, then instructions whose first word is (word count << 16 | opcode).
    constexpr std::uint32_t op_decorate = 71, op_variable = 59, decoration_location = 30, storage_input = 1;
    const std::span<const std::uint32_t> w = module.words;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> located;  // (id, location)
    std::vector<std::uint32_t> inputs;
    for (std::size_t at = 5; at < w.size();) {
        const std::uint32_t count = w[at] >> 16, op = w[at] & 0xffffu;
        if (count == 0 || at + count > w.size()) break;
        if (op == op_decorate && count >= 4 && w[at + 2] == decoration_location) located.emplace_back(w[at + 1], w[at + 3]);
        if (op == op_variable && count >= 4 && w[at + 3] == storage_input) inputs.push_back(w[at + 2]);
        at += count;
    }
    std::uint64_t out = 0;
    for (const auto& [id, location] : located)
        if (location < 64 && std::find(inputs.begin(), inputs.end(), id) != inputs.end()) out |= std::uint64_t(1) << location;
    return out;
}

}  // namespace pace
