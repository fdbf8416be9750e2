/// \file
/// Everything an application draws with: \#include <pace/pace.hpp> and link pace::pace with
/// pace::gl and/or pace::vk (each registers its backend by name when linked). It includes every
/// public header of the libraries pace::pace links (a test checks it stays so); the backends' own
/// headers (pace/gl/gl_backend.hpp, pace/vk/vk_backend.hpp), capture, compare, shaders, window
/// and distributed are included where they are used.
#pragma once

// base: What every room speaks: results and the log, handles, math, images, the profiler, TBB helpers.
#include "pace/base/budget.hpp"
#include "pace/base/byte_mask.hpp"
#include "pace/base/file_io.hpp"
#include "pace/base/first_fit.hpp"
#include "pace/base/handle.hpp"
#include "pace/base/hash.hpp"
#include "pace/base/image.hpp"
#include "pace/base/log.hpp"
#include "pace/base/math.hpp"
#include "pace/base/parallel.hpp"
#include "pace/base/profiler.hpp"
#include "pace/base/resident_memory.hpp"
#include "pace/base/resource_handles.hpp"
#include "pace/base/result.hpp"
#include "pace/base/scratch_vector.hpp"
#include "pace/base/text_lines.hpp"

// stream: The command stream: every command once, recorded, dispatched, dumped and hashed.
#include "pace/stream/barrier.hpp"
#include "pace/stream/command_io.hpp"
#include "pace/stream/command_stream.hpp"
#include "pace/stream/commands.hpp"
#include "pace/stream/indirect.hpp"

// device: Backends, chosen by name at start-up, the resources made on them, and the layers around them.
#include "pace/device/backend.hpp"
#include "pace/device/backend_registry.hpp"
#include "pace/device/buffer.hpp"
#include "pace/device/handle_error.hpp"
#include "pace/device/instance_layout.h"
#include "pace/device/instance_record.hpp"
#include "pace/device/memory_ledger.hpp"
#include "pace/device/null_backend.hpp"
#include "pace/device/parameter_block.hpp"
#include "pace/device/pass_constants.hpp"
#include "pace/device/pipeline.hpp"
#include "pace/device/program.hpp"
#include "pace/device/rasterizer_memory.hpp"
#include "pace/device/render_target.hpp"
#include "pace/device/render_thread.hpp"
#include "pace/device/texture.hpp"
#include "pace/device/validating_backend.hpp"
#include "pace/device/vertex_format.hpp"

// frame: The frame: the scene database, what the application submits, the renderer and its queue.
#include "pace/frame/bounding_sphere.hpp"
#include "pace/frame/camera.hpp"
#include "pace/frame/cull_grid.hpp"
#include "pace/frame/gpu_cull_counts.hpp"
#include "pace/frame/instance.hpp"
#include "pace/frame/instance_arrays.h"
#include "pace/frame/instance_set.hpp"
#include "pace/frame/job_groups.hpp"
#include "pace/frame/lod.hpp"
#include "pace/frame/material.hpp"
#include "pace/frame/mesh.hpp"
#include "pace/frame/radix_sort.hpp"
#include "pace/frame/render_job.hpp"
#include "pace/frame/render_pass.hpp"
#include "pace/frame/render_queue.hpp"
#include "pace/frame/renderable.hpp"
#include "pace/frame/renderer.hpp"
#include "pace/frame/scene_database.hpp"
#include "pace/frame/sort_key.hpp"
#include "pace/frame/submission_list.hpp"

// composite: Frames put together from several devices.
#include "pace/composite/composite.hpp"
#include "pace/composite/multi_device.hpp"

// passes: The passes a frame is made of, and the factory that makes them from a configuration.
#include "pace/passes/clear_pass.hpp"
#include "pace/passes/composite_pass.hpp"
#include "pace/passes/debug_bounds_pass.hpp"
#include "pace/passes/default_pass.hpp"
#include "pace/passes/overlay_pass.hpp"
#include "pace/passes/pass_drawable.hpp"
#include "pace/passes/pass_factory.hpp"
#include "pace/passes/post_process_pass.hpp"
#include "pace/passes/shadow_map_pass.hpp"
#include "pace/passes/sky_box_pass.hpp"

// config: The renderer configuration file.
#include "pace/config/json_lines.hpp"
#include "pace/config/renderer_config.hpp"

// assets: Importers and bakers.
#include "pace/assets/animation_bake.hpp"
#include "pace/assets/gltf_export.hpp"
#include "pace/assets/gltf_import.hpp"
#include "pace/assets/impostor_bake.hpp"
#include "pace/assets/lod_generate.hpp"
#include "pace/assets/mesh_normals.hpp"
#include "pace/assets/mesh_tangents.hpp"
#include "pace/assets/metallic_roughness.hpp"
#include "pace/assets/obj_import.hpp"
#include "pace/assets/skeleton.hpp"
