// What a glTF's JSON declares, read in one pass that builds nothing (nlohmann's SAX parser,
// which does not recurse): how deep it nests, how many values it holds (so what its DOM will
// cost is known before tinygltf builds one), the extensions it requires, and numbers the spec
// says are never negative that are. tinygltf reads a negative byteOffset or index as 0 or as
// "none" without a word, so they are refused here.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace pace {

struct gltf_prescan {
    std::uint32_t depth = 0;           // the deepest nesting of objects and arrays
    std::uint64_t values = 0;          // objects, arrays, strings, numbers and literals
    std::uint64_t string_bytes = 0;    // the bytes of every string and key
    std::vector<std::string> extensions_required;
    std::string problem;               // a negative count, offset or index, or JSON that does not parse
    // What tinygltf's parse will hold at its peak: nlohmann's DOM (about 80 bytes a value, measured
    // on a file of empty arrays) and the strings, copied once into the model.
    std::uint64_t dom_bytes() const;
};

// Stops at the first value nested deeper than `max_depth`, so a file of a million '[' costs
// nothing; `depth` is then max_depth + 1.
gltf_prescan prescan_gltf_json(std::string_view json, std::uint32_t max_depth);

}  // namespace pace
