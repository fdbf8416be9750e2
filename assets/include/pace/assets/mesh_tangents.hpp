/// \file
/// Vertex tangents for normal-mapped meshes that come without them.
#pragma once

#include "pace/frame/mesh.hpp"

namespace pace {

/// Tangents as glTF asks for them when a file has none (its normals and texture coordinates, in
/// MikkTSpace's construction): each triangle's direction of increasing u, projected onto the
/// plane of each corner's normal and weighted by the corner's angle, summed per vertex and
/// orthonormalized; w is +1 where the triangle's texture coordinates wind counter-clockwise, -1
/// where they are mirrored. A vertex shared by triangles of both windings is split in two (the
/// mirrored ones take the copy), so a mirrored seam keeps both halves' tangent frames. Texture
/// coordinates are Pace's (v up, as the exporters that run MikkTSpace see them). Does nothing
/// when the mesh has tangents already; needs a normal and a uv per vertex.
void fill_tangents(mesh_data& m);

}  // namespace pace
