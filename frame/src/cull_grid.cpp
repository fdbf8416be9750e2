#include "pace/frame/cull_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "pace/base/parallel.hpp"

namespace pace {

namespace {

// Spheres per task when building and when clearing the mask; cells per task when culling.
// Fixed sizes, so the work split never depends on the thread count.
constexpr std::size_t build_chunk = std::size_t(1) << 16;
constexpr std::size_t cells_per_task = 64;

// Spheres with a non-finite value or a negative radius: no cell bound covers them.
inline bool irregular(const sphere_soa& s, std::size_t i) {
    return !(std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && std::isfinite(s.z[i]) && std::isfinite(s.r[i]) && s.r[i] >= 0.0f);
}

inline bool sphere_inside(const frustum_planes& p, float x, float y, float z, float r) {
    bool inside = true;
    for (int k = 0; k < 6; ++k) inside &= p[k].normal.x * x + p[k].normal.y * y + p[k].normal.z * z + p[k].d >= -r;
    return inside;
}

}  // namespace

void cull_spheres(const frustum_planes& p, const sphere_soa& s, std::size_t begin, std::size_t end, std::uint8_t* mask) {
    const float* __restrict x = s.x;
    const float* __restrict y = s.y;
    const float* __restrict z = s.z;
    const float* __restrict r = s.r;
    std::uint8_t* __restrict m = mask;
    // The planes as locals: a byte store may alias anything, and would make the loop reload them.
    float nx[6], ny[6], nz[6], d[6];
    for (int k = 0; k < 6; ++k) nx[k] = p[k].normal.x, ny[k] = p[k].normal.y, nz[k] = p[k].normal.z, d[k] = p[k].d;
    for (std::size_t i = begin; i < end; ++i) {
        bool inside = true;
        for (int k = 0; k < 6; ++k) inside &= nx[k] * x[i] + ny[k] * y[i] + nz[k] * z[i] + d[k] >= -r[i];
        m[i] = std::uint8_t(inside);
    }
}

void cull_grid::clear() {
    cells_.clear();
    members_.clear();
    built_ = false;
}

void cull_grid::build(const sphere_soa& s) {
    clear();
    built_ = true;
    const std::size_t n = s.count;
    if (n == 0) return;
    const std::size_t chunks = (n + build_chunk - 1) / build_chunk;

    // The grid spans the sphere centres; its cells are about equal in size along every axis
    // that has extent, and number about n / spheres_per_cell.
    struct box {
        glm::vec3 lo{INFINITY}, hi{-INFINITY};
    };
    std::vector<box> part(chunks);
    parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
        box b;
        for (std::size_t i = c * build_chunk, e = std::min(n, (c + 1) * build_chunk); i < e; ++i) {
            if (irregular(s, i)) continue;
            const glm::vec3 p{s.x[i], s.y[i], s.z[i]};
            b.lo = glm::min(b.lo, p);
            b.hi = glm::max(b.hi, p);
        }
        part[c] = b;
    });
    box all;
    for (const box& b : part) all.lo = glm::min(all.lo, b.lo), all.hi = glm::max(all.hi, b.hi);
    const glm::vec3 extent = glm::max(all.hi - all.lo, glm::vec3(0.0f));  // no regular sphere: lo > hi
    const double target = std::max(1.0, double(n) / double(spheres_per_cell));
    double volume = 1.0;
    int axes = 0;
    for (int a = 0; a < 3; ++a)
        if (extent[a] > 0.0f) volume *= extent[a], ++axes;
    const double size = axes == 0 ? 1.0 : std::pow(volume / target, 1.0 / axes);
    glm::uvec3 dims{1};
    for (int a = 0; a < 3; ++a)
        if (extent[a] > 0.0f && std::isfinite(size) && size > 0.0) dims[a] = std::uint32_t(std::clamp(std::ceil(double(extent[a]) / size), 1.0, 1024.0));
    glm::vec3 scale{0.0f};
    for (int a = 0; a < 3; ++a)
        if (std::isfinite(extent[a]) && extent[a] > 0.0f) scale[a] = float(dims[a]) / extent[a];
    // One more bucket, last, for the irregular spheres: always tested one by one.
    const std::size_t grid_cells = std::size_t(dims.x) * dims.y * dims.z;
    const std::size_t cell_total = grid_cells + 1;
    auto cell_of = [&](std::size_t i) {
        if (irregular(s, i)) return std::uint32_t(grid_cells);
        const glm::vec3 f = (glm::vec3(s.x[i], s.y[i], s.z[i]) - all.lo) * scale;
        glm::uvec3 c{0};
        for (int a = 0; a < 3; ++a)  // written so that a NaN (an infinite extent) lands in cell 0
            if (f[a] > 0.0f) c[a] = std::uint32_t(std::min(f[a], float(dims[a] - 1)));
        return std::uint32_t((std::size_t(c.z) * dims.y + c.y) * dims.x + c.x);
    };

    // A counting sort of the spheres by cell, chunk by chunk (stable: ascending in each cell).
    std::vector<std::uint32_t> cell_ids(n);
    std::vector<std::vector<std::uint32_t>> counts(chunks, std::vector<std::uint32_t>(cell_total, 0));
    parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
        for (std::size_t i = c * build_chunk, e = std::min(n, (c + 1) * build_chunk); i < e; ++i)
            ++counts[c][cell_ids[i] = cell_of(i)];
    });
    std::vector<std::uint32_t> cell_first(cell_total + 1, 0);
    std::uint32_t at = 0;
    for (std::size_t k = 0; k < cell_total; ++k) {
        cell_first[k] = at;
        for (std::size_t c = 0; c < chunks; ++c) {
            const std::uint32_t count = counts[c][k];
            counts[c][k] = at;
            at += count;
        }
    }
    cell_first[cell_total] = at;
    members_.resize(n);
    parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
        for (std::size_t i = c * build_chunk, e = std::min(n, (c + 1) * build_chunk); i < e; ++i)
            members_[counts[c][cell_ids[i]]++] = std::uint32_t(i);
    });
    for (std::size_t k = 0; k < cell_total; ++k)
        if (cell_first[k + 1] > cell_first[k])
            cells_.push_back({{}, {}, cell_first[k], cell_first[k + 1] - cell_first[k], k == grid_cells});
    parallel_for(std::size_t(0), cells_.size(), [&](std::size_t k) {
        cell& c = cells_[k];
        if (c.irregular) return;
        glm::vec3 lo{INFINITY}, hi{-INFINITY};
        for (std::uint32_t m = c.first; m < c.first + c.count; ++m) {
            const std::uint32_t i = members_[m];
            const glm::vec3 p{s.x[i], s.y[i], s.z[i]};
            lo = glm::min(lo, p - s.r[i]);
            hi = glm::max(hi, p + s.r[i]);
        }
        c.lo = lo;
        c.hi = hi;
    });
}

cull_grid::counts cull_grid::cull(const frustum_planes& p, const sphere_soa& s, std::uint8_t* mask) const {
    const std::size_t n = s.count;
    parallel_for(std::size_t(0), (n + build_chunk - 1) / build_chunk, [&](std::size_t c) {
        const std::size_t begin = c * build_chunk;
        std::memset(mask + begin, 0, std::min(n, begin + build_chunk) - begin);
    });
    const std::size_t tasks = (cells_.size() + cells_per_task - 1) / cells_per_task;
    std::vector<counts> part(tasks);
    parallel_for(std::size_t(0), tasks, [&](std::size_t t) {
        counts& out = part[t];
        for (std::size_t k = t * cells_per_task, e = std::min(cells_.size(), (t + 1) * cells_per_task); k < e; ++k) {
            const cell& c = cells_[k];
            const glm::vec3 centre = 0.5f * (c.lo + c.hi), half = 0.5f * (c.hi - c.lo);
            bool outside = false, inside = !c.irregular;
            for (const plane& pl : p) {
                const float dist = glm::dot(pl.normal, centre) + pl.d;
                const float reach = glm::dot(glm::abs(pl.normal), half);
                // Rounding in the bounds and in the spheres' own tests stays far inside this margin.
                const float margin = 1e-4f * (glm::dot(glm::abs(pl.normal), glm::abs(centre)) + reach + std::abs(pl.d) + 1.0f);
                outside |= !c.irregular && dist + reach < -margin;
                inside &= dist - reach > margin;
            }
            const std::uint32_t* members = members_.data() + c.first;
            if (outside) {
                ++out.outside;
            } else if (inside) {
                ++out.inside;
                for (std::uint32_t m = 0; m < c.count; ++m) mask[members[m]] = 1;
            } else {
                ++out.straddling;
                out.tested += c.count;
                for (std::uint32_t m = 0; m < c.count; ++m) {
                    const std::uint32_t i = members[m];
                    mask[i] = std::uint8_t(sphere_inside(p, s.x[i], s.y[i], s.z[i], s.r[i]));
                }
            }
        }
    });
    counts total;
    for (const counts& c : part)
        total.outside += c.outside, total.inside += c.inside, total.straddling += c.straddling, total.tested += c.tested;
    return total;
}

}  // namespace pace
