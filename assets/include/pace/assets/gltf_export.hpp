/// \file
/// glTF 2.0 export through tinygltf, of what the importer reads: an animated model (or a static
/// mesh: no skeleton) as one mesh, a primitive per submesh, materials' baseColorFactor, the
/// skeleton's nodes and skin, and its clips. The buffer is embedded (a data URI in a .gltf, the
/// binary chunk of a .glb); the output is the same bytes for the same model. Morph targets and
/// the materials' other factors and textures are not written.
#pragma once

#include <cstddef>
#include <vector>

#include "pace/base/result.hpp"
#include "pace/assets/skeleton.hpp"

namespace pace {

/// A model as glTF 2.0: a .glb (binary) or a .gltf with its buffer embedded as a data URI.
result<std::vector<std::byte>> export_gltf(const animated_model& model, bool binary);

}  // namespace pace
