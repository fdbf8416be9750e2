/// \file
/// Pipelines: a program plus all fixed-function state, as one value. Backends cache them by key.
#pragma once

#include <cstdint>
#include <string>

#include "pace/device/instance_record.hpp"
#include "pace/device/texture.hpp"
#include "pace/device/vertex_format.hpp"

namespace pace {

/// What a pipeline draws: triangles or lines.
enum class primitive_type : std::uint8_t { triangles, lines };
/// Which faces are not drawn.
enum class cull_mode : std::uint8_t { none, back, front };
/// How a fragment's depth is compared with the target's.
enum class compare_op : std::uint8_t { never, less, less_equal, equal, greater, always };
/// How a fragment's colour meets the target's.
enum class blend_mode : std::uint8_t { opaque, alpha, additive };

/// A pipeline to create: its program, vertex format and fixed-function state.
struct pipeline_desc {
    std::string name{};  ///< debug label
    std::string program{};  ///< shader program in shaders/, e.g. "flat_color"
    vertex_format format{};  ///< the vertex attributes it reads, by stream
    /// The parts of the instance record (instance_record.hpp) the program reads: the backends
    /// declare those attributes only. A program that reads one not declared here reads zeros (GL)
    /// or fails validation (Vulkan); GL refuses such a pipeline when it can tell.
    std::uint8_t instance_inputs = instance_input::standard;
    primitive_type primitive = primitive_type::triangles;  ///< triangles or lines
    cull_mode cull = cull_mode::back;  ///< front faces are counter-clockwise
    bool depth_test = true;  ///< fragments tested against the depth
    bool depth_write = true;  ///< fragments write their depth
    compare_op depth_compare = compare_op::less;  ///< how depths are compared
    blend_mode blend = blend_mode::opaque;  ///< how colours are blended
    texture_format color_format = texture_format::rgba8;  ///< the target's colour format it draws into
    bool has_depth = true;  ///< whether the target it draws into has depth
};

/// A compute pipeline: a compute program (program_desc::compute_source, or a built-in NAME.comp)
/// for dispatch and dispatch_indirect.
struct compute_pipeline_desc {
    std::string name{};  ///< debug label
    std::string program{};  ///< the compute program, built in or the application's
};

/// A stable hash of everything that makes two pipelines differ (the name is a label only).
std::uint64_t pipeline_key(const pipeline_desc& desc);

}  // namespace pace
