#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pace/frame/cull_grid.hpp"
#include "pace/frame/job_groups.hpp"

namespace pace {
namespace {

struct spheres {
    std::vector<float> x, y, z, r;
    sphere_soa soa() const { return {x.data(), y.data(), z.data(), r.data(), x.size()}; }
    void add(float px, float py, float pz, float pr) { x.push_back(px), y.push_back(py), z.push_back(pz), r.push_back(pr); }
};

frustum_planes planes_of(const glm::vec3& eye, const glm::vec3& target, float far_plane) {
    camera c;
    c.look_at(eye, target);
    c.set_perspective(glm::radians(60.0f), 16.0f / 9.0f, 0.1f, far_plane);
    return c.get_frustum().planes;
}

TEST(cull_grid, gives_exactly_the_per_sphere_mask_for_any_view) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> pos(-300.0f, 300.0f), rad(0.0f, 4.0f);
    spheres s;
    for (int i = 0; i < 50'000; ++i) s.add(pos(rng), 0.1f * pos(rng), pos(rng), rad(rng));
    // Spheres no cell bound covers, and spheres exactly on the grid's edges.
    s.add(NAN, 0, 0, 1), s.add(0, 0, INFINITY, 1), s.add(1, 2, 3, -1), s.add(-300, 0, -300, 0), s.add(300, 30, 300, 0);
    cull_grid grid;
    grid.build(s.soa());
    ASSERT_GT(grid.cell_count(), 50u);
    std::vector<std::uint8_t> flat(s.x.size()), hierarchical(s.x.size(), 7);
    for (int view = 0; view < 40; ++view) {
        const glm::vec3 eye{pos(rng), 0.05f * pos(rng), pos(rng)};
        const frustum_planes p = planes_of(eye, {pos(rng), 0.0f, pos(rng)}, view % 2 ? 100.0f : 1000.0f);
        cull_spheres(p, s.soa(), 0, s.x.size(), flat.data());
        const cull_grid::counts c = grid.cull(p, s.soa(), hierarchical.data());
        ASSERT_EQ(hierarchical, flat) << "view " << view;
        EXPECT_EQ(c.outside + c.inside + c.straddling, grid.cell_count());
        EXPECT_LT(c.tested, s.x.size());  // most spheres are decided by their cell
    }
    EXPECT_EQ(flat[50'000], 0);  // NaN centre: never visible
}

TEST(cull_grid, skips_outside_cells_and_takes_inside_cells_whole) {
    spheres s;
    for (int i = 0; i < 400; ++i)
        for (int k = 0; k < 400; ++k) s.add(float(i), 0.0f, -float(k), 0.5f);
    cull_grid grid;
    grid.build(s.soa());
    // Looking down on the grid's middle from above its near edge: the far rows and the sides are out.
    const frustum_planes p = planes_of({200, 60, 50}, {200, 0, -150}, 300.0f);
    std::vector<std::uint8_t> mask(s.x.size());
    const cull_grid::counts c = grid.cull(p, s.soa(), mask.data());
    EXPECT_GT(c.outside, 0u);
    EXPECT_GT(c.inside, 0u);
    EXPECT_LT(c.tested, s.x.size() / 2);
}

TEST(cull_grid, an_empty_or_degenerate_set_builds) {
    spheres s;
    cull_grid grid;
    grid.build(s.soa());
    EXPECT_EQ(grid.cell_count(), 0u);
    for (int i = 0; i < 10'000; ++i) s.add(5, 5, 5, 1);  // every centre the same: one cell
    grid.build(s.soa());
    EXPECT_EQ(grid.cell_count(), 1u);
    std::vector<std::uint8_t> mask(s.x.size());
    grid.cull(planes_of({5, 5, 20}, {5, 5, 5}, 100.0f), s.soa(), mask.data());
    EXPECT_EQ(std::count(mask.begin(), mask.end(), 1), 10'000);
}

TEST(job_groups, equal_job_lists_share_a_group_however_they_were_reached) {
    job_groups g;
    const group_job a{.submesh = 0, .material_key = 1}, b{.submesh = 1, .material_key = 2};
    const std::uint32_t ab = g.with(g.with(job_groups::empty, a), b);
    EXPECT_EQ(g.with(g.with(job_groups::empty, a), b), ab);  // the cached transitions
    const std::uint32_t ba = g.with(g.with(job_groups::empty, b), a);
    EXPECT_NE(ba, ab);  // order is part of a group
    ASSERT_EQ(g.jobs(ab).size(), 2u);
    EXPECT_EQ(g.jobs(ab)[1], b);
    EXPECT_EQ(g.size(), 5u);  // empty, a, ab, b, ba
    g.clear();
    EXPECT_EQ(g.size(), 1u);
    EXPECT_TRUE(g.jobs(job_groups::empty).empty());
}

}  // namespace
}  // namespace pace
