/// \file
/// Programs: a vertex and a fragment shader, or one compute shader, in GLSL 450, made by the
/// application at run time (backend::create_program) or built into Pace (shaders/). Pipelines
/// name them (pipeline_desc::program, compute_pipeline_desc::program). What a program reads is
/// reflected from its source and checked
/// against what is declared here, against its pipelines' vertex formats and against the
/// parameter blocks drawn with it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace pace {

/// An application program to compile: GLSL 450 sources and what it reads.
struct program_desc {
    std::string name{};  ///< what pipelines call it; not the name of a built-in or an earlier program
    /// GLSL 450 sources. `#include "pace.glsl"` gives Pace's declarations: the PACE_UBO and
    /// PACE_TEXTURE binding macros (one source serves GL and Vulkan), the vertex attribute
    /// locations, the instance record's inputs and the pass block. @{
    std::string vertex_source{};
    std::string fragment_source{};
    /// @}
    /// A compute program has this stage alone (vertex and fragment left empty); it reads the pass
    /// block, its parameter block and storage buffers (PACE_STORAGE), and compute pipelines name it.
    std::string compute_source{};
    /// What the application means the program to read; the shaders' reflection must agree.
    /// Left empty, whatever the shaders declare is taken (Pace's built-in programs).
    std::optional<std::uint32_t> constants_size{};  ///< bytes of its material block (set 1, binding 0); 0: none
    std::optional<std::uint32_t> textures{};        ///< sampler slots of its parameter block it reads
};

/// What a program reads, as its compile reflected it (backend::describe_program): what a draw
/// with it must bind. The validating layer checks every draw against it, for the built-in
/// programs as for the application's; docs/programs.md lists the built-in ones'.
struct program_contract {
    std::uint32_t constants_size = 0;  ///< bytes of its material block (set 1, binding 0) it reads; 0: none
    std::uint32_t texture_slots = 0;   ///< 1 + the highest sampler slot of its parameter block it reads; 0: none
    bool compute = false;              ///< a compute program (compute pipelines name it)
};

}  // namespace pace
