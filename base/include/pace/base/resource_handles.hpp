/// \file
/// Handle types for every object Pace creates. Backend objects (buffers, textures, pipelines,
/// parameter blocks, render targets) live in the backend; meshes and materials in the scene database.
#pragma once

#include "pace/base/handle.hpp"

namespace pace {

using buffer_handle = handle<struct buffer_tag>;  ///< A backend's buffer.
using texture_handle = handle<struct texture_tag>;  ///< A backend's texture.
using pipeline_handle = handle<struct pipeline_tag>;  ///< A backend's pipeline (graphics or compute).
using parameter_block_handle = handle<struct parameter_block_tag>;  ///< A backend's parameter block.
/// The invalid render_target_handle{} names the default target: the frame the backend presents.
using render_target_handle = handle<struct render_target_tag>;

using mesh_handle = handle<struct mesh_tag>;  ///< A mesh of a scene_database.
using material_handle = handle<struct material_tag>;  ///< A material of a scene_database.

}  // namespace pace
