// pace-programs: the built-in programs' contracts, as their compile reflects them (the same
// reflection the validating layer checks every draw against): what each reads from a mesh's
// vertices and the instance record, its material block's layout and its texture slots.
// docs/programs.md is this tool's output; a test regenerates it and fails when it differs.
//   pace-programs [OUT.md]   (no OUT: standard output)
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "pace/device/instance_record.hpp"
#include "pace/device/vertex_format.hpp"
#include "pace/shaders/program_compiler.hpp"

namespace {

using namespace pace;

// An input's name as the programs' users know it: the vertex semantic at its location, or the
// part of the instance record (instance_input) at its.
std::string input_name(std::uint32_t location) {
    for (const instance_attribute& a : instance_attributes)
        if (a.location == location)
            return a.input == instance_input::transform ? "transform" : a.input == instance_input::tint ? "tint" : "animation";
    for (vertex_semantic s : all_vertex_semantics)
        if (location_of(s) == location) return std::string(to_string(s));
    return "location " + std::to_string(location);
}

bool is_instance(std::uint32_t location) {
    for (const instance_attribute& a : instance_attributes)
        if (a.location == location) return true;
    return false;
}

// "a, b" of the distinct names, in order (a transform's three rows are one name).
std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i)
        if (std::find(names.begin(), names.begin() + std::ptrdiff_t(i), names[i]) == names.begin() + std::ptrdiff_t(i))
            out += (out.empty() ? "" : ", ") + names[i];
    return out.empty() ? "—" : out;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc > 2 || (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h"))) {
        std::fprintf(argc > 2 ? stderr : stdout, "usage: pace-programs [OUT.md]\n"
                                                 "  the built-in programs' inputs, material blocks and texture slots\n");
        return argc > 2 ? 2 : 0;
    }
    std::ostringstream out;
    out << "# The built-in programs\n\n"
           "Written by `pace-programs` from each program's compile (its reflection, the one the validating\n"
           "layer checks every draw against); a test regenerates this file and fails when it differs. A\n"
           "pipeline names a program (`pipeline_desc::program`); its vertex format must carry the vertex\n"
           "inputs and its `instance_inputs` the instance inputs (checked when the pipeline is made); every\n"
           "draw must bind a parameter block with at least the material block's bytes (laid out as below,\n"
           "std140) and a texture at each slot (checked at the draw). A skinned program's `palette` is the\n"
           "baked bone palette (pace.glsl's `pace_skin_matrix`).\n\n"
           "| program | vertex inputs | instance inputs | material block (bytes: members at offsets) | textures (slot: name) |\n"
           "|---|---|---|---|---|\n";
    program_set programs;
    int failed = 0;
    for (const std::string& name : built_in_programs()) {
        auto found = programs.find(name);
        if (!found) {
            std::fprintf(stderr, "pace-programs: %s\n", found.err().message.c_str());
            ++failed;
            continue;
        }
        const program_interface& io = (*found)->interface;
        std::vector<std::string> vertex, instance;
        std::vector<program_interface::input> inputs = io.vertex_inputs;
        std::sort(inputs.begin(), inputs.end(), [](const auto& a, const auto& b) { return a.location < b.location; });
        for (const program_interface::input& in : inputs)
            (is_instance(in.location) ? instance : vertex).push_back(input_name(in.location));
        std::string block = io.constants_size ? std::to_string(io.constants_size) + ":" : "—";
        for (const program_interface::member& m : io.constants)
            block += " `" + m.type + " " + m.name.substr(m.name.rfind('.') + 1) + "` " + std::to_string(m.offset) + (&m == &io.constants.back() ? "" : ",");
        std::string textures;
        for (const program_interface::sampler& s : io.samplers)
            textures += (textures.empty() ? "" : ", ") + std::to_string(s.slot) + ": `" + s.type + " " + s.name + "`";
        out << "| `" << name << "`" << ((*found)->is_compute() ? " (compute)" : "") << " | " << joined(vertex) << " | "
            << joined(instance) << " | " << block << " | " << (textures.empty() ? "—" : textures) << " |\n";
    }
    if (argc == 2) {
        std::ofstream file(argv[1], std::ios::binary);
        if (!(file << out.str())) {
            std::fprintf(stderr, "pace-programs: cannot write %s\n", argv[1]);
            return 1;
        }
    } else {
        std::cout << out.str();
    }
    return failed ? 1 : 0;
}
