// The crowd scene's built-in agent: a simple standing figure (head, torso, arms and legs as
// closed ellipsoids and capped cylinders), 1.8 units tall, feet at y = 0, facing +Z, with
// normals. Three submeshes, one material each: skin, shirt, trousers.
#pragma once

#include "pace/mesh.hpp"

namespace pace::pacemark {

mesh_data make_figure();

}  // namespace pace::pacemark
