// LOD generation (meshoptimizer) and impostor baking: what they make, and what they refuse.
#include <gtest/gtest.h>

#include <cmath>

#include "pace/assets/impostor_bake.hpp"
#include "pace/assets/lod_generate.hpp"
#include "pace/device/null_backend.hpp"
#include "pace/scenes/figure.hpp"

namespace pace {
namespace {

TEST(lod_generate, coarser_levels_keep_every_material_with_fewer_triangles_and_more_error) {
    const mesh_data figure = pacemark::make_figure();
    auto levels = generate_lods(figure, {.ratios = {0.25f, 0.07f}});
    ASSERT_TRUE(levels.ok()) << levels.err().message;
    ASSERT_EQ(levels->size(), 3u);
    EXPECT_EQ((*levels)[0].mesh.indices.size(), figure.indices.size());
    EXPECT_EQ((*levels)[0].error, 0.0f);
    for (std::size_t l = 1; l < levels->size(); ++l) {
        const lod_mesh& coarse = (*levels)[l];
        const lod_mesh& fine = (*levels)[l - 1];
        EXPECT_LT(coarse.mesh.indices.size(), fine.mesh.indices.size()) << l;
        EXPECT_GT(coarse.error, fine.error) << l;
        EXPECT_EQ(coarse.mesh.submeshes.size(), figure.submeshes.size()) << l;
        EXPECT_EQ(coarse.mesh.positions.size(), figure.positions.size()) << l;  // the levels share vertices
        for (std::uint32_t i : coarse.mesh.indices) ASSERT_LT(i, coarse.mesh.positions.size());
    }
    // About the ratio asked for: within a factor of two of a quarter of the triangles.
    const double kept = double((*levels)[1].mesh.indices.size()) / double(figure.indices.size());
    EXPECT_GT(kept, 0.125);
    EXPECT_LT(kept, 0.5);
}

TEST(lod_generate, refuses_a_mesh_without_geometry_and_ratios_out_of_order) {
    mesh_data empty{.name = "empty"};
    auto none = generate_lods(empty);
    ASSERT_FALSE(none.ok());
    EXPECT_NE(none.err().message.find("mesh 'empty' has no geometry"), std::string::npos) << none.err().message;
    auto order = generate_lods(pacemark::make_figure(), {.ratios = {0.1f, 0.5f}});
    ASSERT_FALSE(order.ok());
    EXPECT_NE(order.err().message.find("ratios decrease"), std::string::npos) << order.err().message;
    mesh_data stray = pacemark::make_figure();
    stray.indices[4] = std::uint32_t(stray.positions.size());
    auto past = generate_lods(stray);
    ASSERT_FALSE(past.ok());
    EXPECT_NE(past.err().message.find("index past its vertices"), std::string::npos) << past.err().message;
}

TEST(impostor_bake, refuses_a_mesh_without_geometry_and_bad_views) {
    auto b = make_null_backend();
    mesh_data empty{.name = "nothing"};
    auto none = impostor_atlas::bake(*b, empty);
    ASSERT_FALSE(none.ok());
    EXPECT_NE(none.err().message.find("impostor: mesh 'nothing' has no geometry"), std::string::npos) << none.err().message;
    auto views = impostor_atlas::bake(*b, pacemark::make_figure(), {.views = 0});
    ASSERT_FALSE(views.ok());
    EXPECT_NE(views.err().message.find("0 views"), std::string::npos) << views.err().message;
    auto wide = impostor_atlas::bake(*b, pacemark::make_figure(), {.views = 64, .tile_width = 512});
    EXPECT_FALSE(wide.ok());
}

TEST(impostor_bake, the_quad_spans_the_mesh_from_every_side) {
    auto b = make_null_backend();
    const mesh_data figure = pacemark::make_figure();
    auto atlas = impostor_atlas::bake(*b, figure, {.views = 8});
    ASSERT_TRUE(atlas.ok()) << atlas.err().message;
    EXPECT_EQ(atlas->views(), 8u);
    const std::vector<glm::vec3>& q = atlas->quad().positions;
    ASSERT_EQ(q.size(), 4u);
    for (const glm::vec3& p : figure.positions) {
        EXPECT_LE(std::sqrt(p.x * p.x + p.z * p.z), q[1].x);  // the widest distance from the axis
        EXPECT_GE(p.y - atlas->centre_height(), q[0].y);
        EXPECT_LE(p.y - atlas->centre_height(), q[2].y);
    }
    const parameter_block_desc pd = atlas->parameters({0, 1, 0}, 0.3f);
    EXPECT_EQ(pd.textures.size(), 2u);
    EXPECT_EQ(atlas->pipeline().program, "impostor");
}

}  // namespace
}  // namespace pace
