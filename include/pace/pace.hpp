// Everything an application draws with: #include <pace/pace.hpp> and link pace::pace with
// pace::gl and/or pace::vk (each registers its backend by name when linked). The backends' own
// headers (pace/gl/gl_backend.hpp, pace/vk/vk_backend.hpp) add what is particular to each.
#pragma once

// Backends, chosen by name at start-up, and the resources made on them.
#include "pace/backend.hpp"
#include "pace/backend_registry.hpp"
#include "pace/render_thread.hpp"
#include "pace/validating_backend.hpp"

// The scene: meshes and materials in the database, and what the application submits.
#include "pace/camera.hpp"
#include "pace/image.hpp"
#include "pace/instance.hpp"
#include "pace/instance_record.hpp"
#include "pace/instance_set.hpp"
#include "pace/lod.hpp"
#include "pace/material.hpp"
#include "pace/mesh.hpp"
#include "pace/scene_database.hpp"
#include "pace/submission_list.hpp"

// Frames: the renderer and its passes.
#include "pace/clear_pass.hpp"
#include "pace/default_pass.hpp"
#include "pace/renderer.hpp"
#include "pace/shadow_map_pass.hpp"
#include "pace/sky_box_pass.hpp"

// Importers and bakers, and the renderer configuration file.
#include "pace/animation_bake.hpp"
#include "pace/gltf_export.hpp"
#include "pace/gltf_import.hpp"
#include "pace/lod_generate.hpp"
#include "pace/obj_import.hpp"
#include "pace/skeleton.hpp"
#include "pace/pass_factory.hpp"
