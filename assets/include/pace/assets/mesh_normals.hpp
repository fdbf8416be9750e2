/// \file
/// Vertex normals for meshes that come without them.
#pragma once

#include "pace/frame/mesh.hpp"

namespace pace {

/// Area-weighted vertex normals (each triangle adds its cross product to its corners), where the
/// mesh has no normal per vertex; a vertex of no triangle gets +Y.
void fill_normals(mesh_data& m);

}  // namespace pace
