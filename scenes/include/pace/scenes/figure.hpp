/// \file
/// The crowd scene's built-in agent: a simple standing figure (head, torso, arms and legs as
/// closed ellipsoids and capped cylinders), 1.8 units tall, feet at y = 0, facing +Z, with
/// normals. Three submeshes, one material each: skin, shirt, trousers.
/// 
/// The walker is the same figure skinned to an 11-joint skeleton (hips, spine, head, upper arms,
/// forearms, thighs, shins; bound in the pose it stands in) with two looping clips: "walk" (one
/// stride of each leg in a second, walk_stride units covered) and "idle" (two seconds of
/// breathing and looking about). Vertices follow one joint, or two across the elbows, knees and
/// waist, with weights that blend over a few centimetres.
#pragma once

#include "pace/frame/mesh.hpp"
#include "pace/assets/skeleton.hpp"

namespace pace::pacemark {

mesh_data make_figure();

animated_model make_walker();
/// The ground the walk clip covers in one cycle (its playback speed is the walking speed over this).
inline constexpr float walk_stride = 1.55f;

}  // namespace pace::pacemark
