// Materials: what a surface looks like, as the render queue sees it. Each material pass is a
// pipeline plus a parameter block; pass_count > 1 draws the same instances once per pass.
// The material's sort id is its 16 bits of the sort key (see sort_key.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "pace/resource_handles.hpp"

namespace pace {

struct material_pass {
    pipeline_handle pipeline;
    parameter_block_handle parameters;
};

struct material_desc {
    std::string name;
    std::vector<material_pass> passes;  // at least one
    bool translucent = false;           // drawn after opaque jobs, back to front
};

struct material {
    std::string name;
    std::vector<material_pass> passes;
    bool translucent = false;
    std::uint16_t sort_id = 0;  // assigned by the scene database, in creation order

    std::uint32_t pass_count() const { return static_cast<std::uint32_t>(passes.size()); }
};

}  // namespace pace
