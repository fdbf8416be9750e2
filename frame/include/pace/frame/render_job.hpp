/// \file
/// A render job: everything one draw of one submesh needs, as plain data that is cheap to copy
/// and safe to read from many threads while passes run.
#pragma once

#include <cstdint>

#include "pace/frame/material.hpp"
#include "pace/base/resource_handles.hpp"

namespace pace {

/// One draw's worth of state: mesh, submesh, material, transform index and sort key.
struct render_job {
    std::uint64_t key = 0;         ///< sort key; precompiled lists store it, others key per frame
    mesh_handle mesh{};  ///< what it draws
    material_handle material{};  ///< with what
    std::uint32_t submesh = 0;  ///< which submesh of the mesh
    std::uint32_t transform = 0;   ///< index into the owning submission list's transforms
    std::uint16_t material_key = 0;  ///< the material's sort id, cached at submission
    bool translucent = false;  ///< drawn after opaque jobs, back to front (the material's, cached)
    std::uint8_t contexts = material_context::bit(material_context::world);  ///< the material's, cached
};

}  // namespace pace
