/// \file
/// The one path every program takes, built-in or the application's: its GLSL 450 is compiled
/// with glslang (the library) for Vulkan 1.3 to SPIR-V, and its interface reflected from that
/// compile and checked against the program's description. GL compiles the same spliced GLSL
/// in its driver: the images the existing GL path draws stay what they are, and GL needs no
/// SPIR-V extension. Compiled programs are kept per process, so a backend made again compiles
/// nothing twice.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pace/device/program.hpp"
#include "pace/base/result.hpp"
#include "pace/device/vertex_format.hpp"

namespace pace {

/// What a program reads, reflected from its shaders (the variables it uses, not only declares).
struct program_interface {
    /// One vertex or instance input of a program, as reflected.
    struct input {
        std::string name{};  ///< as the shader names it
        std::uint32_t location = 0;  ///< its location
    };
    /// One member of its material block, as reflected: a GLSL type ("vec4", "float[4]").
    struct member {
        std::string name{};  ///< as glslang names it ("material_block.color")
        std::uint32_t offset = 0;  ///< bytes into the block
        std::string type{};  ///< its GLSL type
    };
    /// One sampler of its parameter block: the block's texture `slot` (set 1, binding slot + 1).
    struct sampler {
        std::string name{};  ///< as the shader names it
        std::uint32_t slot = 0;  ///< the parameter block's texture it reads
        std::string type{};  ///< its GLSL type ("sampler2D")
    };
    std::vector<input> vertex_inputs{};       ///< the vertex stage's located inputs
    std::vector<member> constants{};          ///< its material block's members, by offset
    std::vector<sampler> samplers{};          ///< by slot
    std::uint32_t constants_size = 0;       ///< its material block (set 1, binding 0); 0: none read
    std::uint32_t texture_slots = 0;        ///< 1 + the highest sampler slot read; 0: none
    std::uint32_t storage_slots = 0;        ///< bit s: storage buffer slot s (set 2, binding s) declared
    std::uint32_t storage_writes = 0;       ///< bit s: slot s declared without readonly
    std::uint32_t local_size[3] = {0, 0, 0};  ///< a compute program's workgroup size
};

/// A program compiled to SPIR-V for each stage, with its reflected interface.
struct compiled_program {
    std::string name{};  ///< the program's name
    /// pace.glsl spliced in: what GL compiles @{
    std::string vertex_glsl{}, fragment_glsl{}, compute_glsl{};
    /// @}
    /// for Vulkan 1.3 @{
    std::vector<std::uint32_t> vertex_spirv{}, fragment_spirv{}, compute_spirv{};
    /// @}
    program_interface interface{};  ///< what it reads

    /// Whether it is a compute program.
    bool is_compute() const { return !compute_spirv.empty(); }
};

/// Compiles and checks `desc`. Errors name the program, the stage's source ("wave.frag") and
/// the line; a reflection that disagrees with the description names both sides.
result<std::shared_ptr<const compiled_program>> compile_program(const program_desc& desc);

/// The names of the built-in programs of shaders/, in order.
std::vector<std::string> built_in_programs();

/// The programs a backend knows by name: the built-in ones of shaders/, compiled when first
/// named, and those the application added.
class program_set {
public:
    /// A built-in program or an added one; the error lists the built-in names.
    result<const compiled_program*> find(const std::string& name);
    /// Compiles the application's program and adds it; a name already taken (built in or added)
    /// is an error.
    result<const compiled_program*> add(const program_desc& desc);
    /// Forgets the application's program `name`.
    void remove(const std::string& name) { programs_.erase(name); }
    /// What a draw with program `name` must bind (backend::describe_program), from its
    /// reflection; find()'s error when there is no such program.
    result<program_contract> contract(const std::string& name);

private:
    std::map<std::string, std::shared_ptr<const compiled_program>> programs_;
};

/// Where a pipeline's program reads an input that its vertex format or instance inputs leave out:
/// the error naming the pipeline, the program and the input; nothing when all are provided.
status check_vertex_inputs(const compiled_program& program, const std::string& pipeline, const vertex_format& format,
                           std::uint8_t instance_inputs);

}  // namespace pace
