/// \file
/// The validating layer (NVRHI's validation decorator, sokol_gfx's checks): a backend wrapped
/// around any other that owns every check of how the API is used. It keeps its own record of the
/// objects it saw created (sizes, kinds, usages, formats), checks each call and each command of a
/// stream against them and against the pass state, and hands the inner backend only what is
/// valid: a stream with a mistake runs without the offending commands (and without the draws that
/// depended on them), and the frame still ends balanced. Each check has its own log code
/// (log.hpp, validate_*) and one wording; the success path allocates nothing.
/// 
/// On by default in debug builds and in the tests (backend_options::validate); --validate in the
/// tools.
#pragma once

#include <memory>

#include "pace/device/backend.hpp"

namespace pace {

/// Limits a validated stream keeps to; past them a draw or a viewport is refused.
struct validation_limits {
    std::uint32_t default_width = 1280;  ///< the default target's size (backend_options)
    std::uint32_t default_height = 720;  ///< the default target's height
    std::uint32_t max_texture_size = 16384;        ///< texels a side, textures and targets
    std::uint32_t max_instances_per_draw = 1u << 24;  ///< instances one draw may draw
};

/// `inner` with every call and command checked first: a mistake is an error naming it, and the
/// inner backend sees only valid streams.
std::unique_ptr<backend> make_validating_backend(std::unique_ptr<backend> inner, const validation_limits& limits = {});

}  // namespace pace
