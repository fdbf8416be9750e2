/// \file
/// glTF 2.0 import (.gltf with embedded or external buffers, and .glb) through tinygltf: the
/// scene's meshes (each primitive a submesh: POSITION, NORMAL, TEXCOORD_0, TANGENT, JOINTS_0,
/// WEIGHTS_0, indices of any width), their metallic-roughness materials (every factor and
/// texture, KHR_materials_emissive_strength, alpha modes, doubleSided; tangents generated where a
/// normal texture needs them and the file has none), and its skins with the node hierarchy,
/// inverse bind matrices and animations (translation, rotation, scale; LINEAR, STEP and
/// CUBICSPLINE). Files as packers write them are read: KHR_mesh_quantization
/// (integer attributes; a dequantization folded into every inverse bind matrix is taken back
/// out, so the bind pose stands at its own size), EXT_meshopt_compression (views decoded by
/// meshoptimizer) and KHR_texture_transform (on the base colour texture). An optional extension
/// Pace does not read is a warning naming it.
/// 
/// A file with a skin, or whose animation moves a mesh node, is one rigged model: every skin's
/// joints in one skeleton, each unskinned mesh that animation moves a rigid joint of its node,
/// the meshes nothing moves on one still joint. A file with neither gives its meshes placed by
/// their nodes.
/// Every malformed input is an error naming the file and the element (accessor, primitive, skin,
/// node, animation channel); external files must lie in the file's own folder; the JSON's
/// nesting, the vertex, joint and key counts and the images are bounded, and what the file will
/// cost in memory (its JSON's parse, its images decoded, once each however many times they are
/// named, and its mesh arrays) is charged to a budget before it is paid. A file that requires an
/// extension Pace does not read is refused, naming it, as the glTF specification asks.
#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string_view>

#include "pace/base/result.hpp"
#include "pace/assets/skeleton.hpp"

namespace pace {

inline constexpr std::uint64_t max_gltf_bytes = 256ull << 20;  ///< The largest glTF file (and its buffers) read.

/// What a glTF file may declare before it is refused: bytes, counts and nesting.
struct gltf_limits {
    std::uint32_t max_vertices = 1u << 24;  ///< vertices of all primitives together
    std::uint32_t max_indices = 1u << 26;  ///< indices of all primitives together
    std::uint32_t max_joints = 1024;      ///< a palette row holds 3 texels a joint (animation_bake.hpp)
    std::uint32_t max_nodes = 1u << 16;  ///< nodes of the scene
    std::uint64_t max_keys = 1u << 22;    ///< animation keys in all
    std::uint32_t max_json_depth = 64;  ///< the JSON's nesting
    std::uint32_t max_submeshes = 1024;  ///< primitives of distinct materials, after runs of one material are merged
    std::uint32_t max_morph_targets = 64;  ///< animated morph targets of all meshes together (and a primitive's)
    /// Bytes the import may hold at once: the file, the JSON's parse, decoded images and the mesh's
    /// arrays (0: the process's budget, budget.hpp). Past it the file is refused before it is read further.
    std::uint64_t memory_budget = 0;
};

/// Reads a glTF 2.0 file (.gltf or .glb) with its buffers and textures beside it; errors name the
/// file and the element.
result<animated_model> import_gltf(const std::filesystem::path& path, const gltf_limits& limits = {});
/// The file's bytes; `name` stands for it in errors. External buffers and images are read from
/// beside `path` when it is given, and refused when it is not.
result<animated_model> import_gltf_bytes(std::span<const std::byte> bytes, std::string_view name,
                                         const std::filesystem::path& path = {}, const gltf_limits& limits = {});

}  // namespace pace
