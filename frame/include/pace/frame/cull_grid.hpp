/// \file
/// Frustum culling of structure-of-arrays bounding spheres. cull_spheres is the per-sphere test,
/// a branch-free loop that writes a mask byte per sphere (it vectorizes); cull_grid is the
/// hierarchical cull over a uniform grid of the spheres (thesis chapter 6: flat grids traverse in
/// parallel well): a cell wholly outside the frustum is skipped, a cell wholly inside is taken
/// without testing its spheres, and only the spheres of straddling cells are tested. A cell is
/// called outside or inside only with a margin, so the mask is exactly the per-sphere test's.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "pace/frame/camera.hpp"

namespace pace {

/// Bounding spheres as structure of arrays, for the culling loops.
struct sphere_soa {
    const float* x = nullptr;  ///< centres' x
    const float* y = nullptr;  ///< centres' y
    const float* z = nullptr;  ///< centres' z
    const float* r = nullptr;  ///< radii
    std::size_t count = 0;  ///< spheres
};

using frustum_planes = std::array<plane, 6>;  ///< Six planes, inside positive (frustum's order).

/// mask[i] = 1 when sphere i of [begin, end) is not wholly outside any plane, else 0.
void cull_spheres(const frustum_planes& p, const sphere_soa& s, std::size_t begin, std::size_t end, std::uint8_t* mask);

/// A grid over a set of spheres that culls whole cells before testing their spheres.
class cull_grid {
public:
    /// Below this many spheres a grid does not pay for its cells; the flat test runs instead.
    static constexpr std::size_t min_spheres = std::size_t(1) << 13;
    static constexpr std::size_t spheres_per_cell = 512;  ///< Spheres a cell holds, about.

    /// Buckets the spheres into cells (in parallel; the result is the same for any thread count).
    void build(const sphere_soa& s);
    /// Forgets the cells.
    void clear();
    /// Whether build() made cells.
    bool built() const { return built_; }
    /// Cells made.
    std::size_t cell_count() const { return cells_.size(); }

    /// What a cull did: cells taken whole, dropped whole, and spheres tested.
    struct counts {
        /// cells @{
        std::uint32_t outside = 0, inside = 0, straddling = 0;
        /// @}
        std::uint32_t tested = 0;                               ///< spheres tested one by one
    };
    /// Writes mask[i] for every sphere of `s` (the spheres the grid was built on).
    counts cull(const frustum_planes& p, const sphere_soa& s, std::uint8_t* mask) const;

private:
    struct cell {
        glm::vec3 lo{}, hi{};  ///< bounds of its spheres
        std::uint32_t first = 0, count = 0;  ///< its spheres in members_
        bool irregular = false;  ///< non-finite or negative-radius spheres: always tested
    };
    std::vector<cell> cells_;              ///< non-empty cells
    std::vector<std::uint32_t> members_;   ///< sphere indices, cell by cell, ascending in each
    bool built_ = false;
};

}  // namespace pace
