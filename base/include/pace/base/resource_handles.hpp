/// \file
/// Handle types for every object Pace creates. Backend objects (buffers, textures, pipelines,
/// parameter blocks, render targets) live in the backend; meshes and materials in the scene database.
#pragma once

#include "pace/base/handle.hpp"

namespace pace {

using buffer_handle = handle<struct buffer_tag>;
using texture_handle = handle<struct texture_tag>;
using pipeline_handle = handle<struct pipeline_tag>;
using parameter_block_handle = handle<struct parameter_block_tag>;
/// The invalid render_target_handle{} names the default target: the frame the backend presents.
using render_target_handle = handle<struct render_target_tag>;

using mesh_handle = handle<struct mesh_tag>;
using material_handle = handle<struct material_tag>;

}  // namespace pace
