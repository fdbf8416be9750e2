// The glTF importer from memory (.gltf text or .glb), external files refused: what it returns is
// whole, and a skinned model bakes.
#include <cstddef>
#include <cstdint>
#include <span>

#include "pace/assets/animation_bake.hpp"
#include "pace/assets/gltf_import.hpp"
#include "pace/base/log.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const bool quiet = (pace::set_logger([](pace::log_level, pace::log_code, std::string_view) {}), true);
    (void)quiet;
    // Small limits keep each input quick: the bounds are what is being tested, not their size.
    const pace::gltf_limits limits{.max_vertices = 1u << 16, .max_indices = 1u << 18, .max_joints = 64, .max_nodes = 1024,
                                   .max_keys = 1u << 14};
    auto m = pace::import_gltf_bytes(std::as_bytes(std::span(data, size)), "fuzz.gltf", {}, limits);
    if (!m) return 0;
    const pace::mesh_data& mesh = m->mesh;
    for (std::uint32_t i : mesh.indices)
        if (i >= mesh.positions.size()) __builtin_trap();
    for (const pace::submesh_data& s : mesh.submeshes)
        if (std::uint64_t(s.first_index) + s.index_count > mesh.indices.size() || s.material >= mesh.materials.size())
            __builtin_trap();
    const std::uint32_t joints = m->skeleton.joint_count();
    for (std::size_t v = 0; v < mesh.joints.size(); ++v)
        for (int k = 0; k < 4; ++k)
            if (mesh.weights[v][k] > 0.0f && mesh.joints[v][k] >= joints) __builtin_trap();
    if (joints > 0) (void)pace::bake_palette(m->skeleton, m->clips, {.rate = 4.0f});
    return 0;
}
