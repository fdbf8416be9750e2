#include "pace/assets/lod_generate.hpp"

#include <meshoptimizer.h>

#include <string>

namespace pace {

namespace {

// The submesh's indices simplified to about `target` indices (a multiple of 3).
std::vector<std::uint32_t> simplify(const mesh_data& m, std::span<const std::uint32_t> indices, std::size_t target,
                                    float max_error, float& error) {
    std::vector<std::uint32_t> out(indices.size());
    const float* positions = &m.positions[0].x;
    std::size_t n = meshopt_simplify(out.data(), indices.data(), indices.size(), positions, m.positions.size(),
                                     sizeof(glm::vec3), target, max_error, 0, &error);
    // Closed parts with few triangles stop early under the error bound; the sloppy simplifier
    // merges vertices in a grid and reaches the count (at more error, which far levels allow).
    if (n > target + target / 2) {
        std::vector<std::uint32_t> sloppy(indices.size());
        float sloppy_error = 0.0f;
        const std::size_t s = meshopt_simplifySloppy(sloppy.data(), indices.data(), indices.size(), positions,
                                                     m.positions.size(), sizeof(glm::vec3), target, 4.0f * max_error,
                                                     &sloppy_error);
        if (s >= 3 && s < n) {
            out.swap(sloppy);
            n = s;
            error = sloppy_error;
        }
    }
    out.resize(n);
    return out;
}

}  // namespace

result<std::vector<lod_mesh>> generate_lods(const mesh_data& mesh, const lod_generate_options& options) {
    if (mesh.positions.empty() || mesh.indices.empty() || mesh.submeshes.empty())
        return make_error(log_code::invalid_argument, "LOD: mesh '" + mesh.name + "' has no geometry");
    float previous = 1.0f;
    for (float r : options.ratios) {
        if (!(r > 0.0f && r < previous))
            return make_error(log_code::invalid_argument, "LOD: ratio " + std::to_string(r) + " of mesh '" + mesh.name +
                                                              "' is not in (0, " + std::to_string(previous) +
                                                              ") (ratios decrease, finest first)");
        previous = r;
    }
    for (const submesh_data& sm : mesh.submeshes)
        if (std::size_t(sm.first_index) + sm.index_count > mesh.indices.size())
            return make_error(log_code::out_of_range, "LOD: mesh '" + mesh.name + "' has a submesh past its indices");
    for (std::uint32_t i : mesh.indices)
        if (i >= mesh.positions.size())
            return make_error(log_code::out_of_range, "LOD: mesh '" + mesh.name + "' has an index past its vertices");

    std::vector<lod_mesh> levels;
    for (std::size_t level = 0; level <= options.ratios.size(); ++level) {
        mesh_data out = mesh;
        float level_error = 0.0f;
        out.name = mesh.name + ".lod" + std::to_string(level);
        out.indices.clear();
        out.submeshes.clear();
        for (const submesh_data& sm : mesh.submeshes) {
            const std::span<const std::uint32_t> in(mesh.indices.data() + sm.first_index, sm.index_count);
            std::vector<std::uint32_t> kept;
            if (level == 0) {
                kept.assign(in.begin(), in.end());
            } else {
                const auto target = std::size_t(float(in.size() / 3) * options.ratios[level - 1]) * 3;
                float error = 0.0f;
                kept = simplify(mesh, in, std::max<std::size_t>(target, 3), options.max_error, error);
                level_error = std::max(level_error, error);
            }
            std::vector<std::uint32_t> ordered(kept.size());
            meshopt_optimizeVertexCache(ordered.data(), kept.data(), kept.size(), mesh.positions.size());
            if (ordered.empty()) continue;  // simplified away: the submesh is gone at this level
            out.submeshes.push_back({std::uint32_t(out.indices.size()), std::uint32_t(ordered.size()), sm.material});
            out.indices.insert(out.indices.end(), ordered.begin(), ordered.end());
        }
        if (out.submeshes.empty())
            return make_error(log_code::invalid_argument, "LOD: level " + std::to_string(level) + " of mesh '" + mesh.name +
                                                              "' has no triangles left");
        levels.push_back({std::move(out), level_error});
    }
    return levels;
}

}  // namespace pace
