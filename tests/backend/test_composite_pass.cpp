// Sort-last and sort-first compositing on every backend: a field of overlapping quads drawn whole,
// and drawn again as three layers (each a third of the quads, over the whole frame) whose colour
// and depth read_depth_frame reads back; the CPU's depth_composite and the composite pass on the
// device both give the whole frame to the bit, and so do the frame's tiles put together by the
// pass.
#include <random>

#include "backend_fixture.hpp"
#include "pace/composite/composite.hpp"
#include "pace/passes/composite_pass.hpp"
#include "pace/passes/default_pass.hpp"
#include "pace/frame/instance.hpp"
#include "pace/frame/renderer.hpp"
#include "pace/frame/scene_database.hpp"

namespace pace::test {
namespace {

class composite_pass_test : public backend_test {
protected:
    static constexpr glm::vec4 clear{0.1f, 0.2f, 0.3f, 1.0f};
    // Quads at random places, sizes, colours and depths (no two at one depth), and which layer
    // of `layers` draws each (every one: layer ~0u).
    image_rgba8 draw_field(std::uint32_t layers, std::uint32_t layer, depth_frame* read = nullptr) {
        scene_database db(*b);
        mesh_data quad;
        quad.name = "quad";
        quad.positions = {{-0.5f, -0.5f, 0.0f}, {0.5f, -0.5f, 0.0f}, {0.5f, 0.5f, 0.0f}, {-0.5f, 0.5f, 0.0f}};
        quad.indices = {0, 1, 2, 0, 2, 3};
        quad.submeshes = {{0, 6, 0}};
        quad.materials = {{"quad"}};
        const pipeline_handle p = kit->pipeline({.name = "test.flat", .program = "flat_color", .format = interleaved_format(quad),
                                                 .cull = cull_mode::none, .depth_test = true, .depth_write = true});
        std::vector<mesh_handle> meshes;
        for (int c = 0; c < 5; ++c) {
            auto m = db.add_material({.name = "m" + std::to_string(c),
                                      .passes = {{p, color({0.2f * float(c), 1.0f - 0.2f * float(c), 0.5f, 1.0f})}}});
            EXPECT_TRUE(m.ok());
            auto mesh = db.add_mesh(quad, std::span(&*m, 1));
            EXPECT_TRUE(mesh.ok());
            meshes.push_back(*mesh);
        }
        renderer r(*b, db);
        std::mt19937 rng(3);
        std::uniform_real_distribution<float> unit(0.0f, 1.0f);
        for (std::uint32_t i = 0; i < 120; ++i) {
            const glm::mat4 m = glm::translate(glm::mat4(1.0f), {unit(rng) * 8.0f - 4.0f, unit(rng) * 8.0f - 4.0f, -2.0f - 0.05f * float(i)}) *
                                glm::rotate(glm::mat4(1.0f), unit(rng) * 3.0f, glm::vec3(0, 0, 1)) *
                                glm::scale(glm::mat4(1.0f), glm::vec3(0.5f + 2.0f * unit(rng)));
            const mesh_handle mesh = meshes[rng() % meshes.size()];
            if (layer == ~0u || i % layers == layer) {
                EXPECT_TRUE(r.submit(instance(mesh, m)));
            }
        }
        auto pass = std::make_unique<default_pass>("world");
        pass->clear_color = clear;
        pass->camera.set_perspective(glm::radians(60.0f), 1.0f, 0.1f, 100.0f);
        r.add_pass(std::move(pass));
        EXPECT_TRUE(r.render().ok());
        if (read) {
            auto f = read_depth_frame(*b);
            EXPECT_TRUE(f.ok()) << f.err().message;
            *read = std::move(*f);
        }
        auto img = b->read_pixels({});
        EXPECT_TRUE(img.ok());
        return *img;
    }
    // The frame a composite pass draws from what was set on it.
    image_rgba8 composite_on_device(std::unique_ptr<composite_pass> pass) {
        scene_database db(*b);
        renderer r(*b, db);
        r.add_pass(std::move(pass));
        EXPECT_TRUE(r.render().ok());
        auto img = b->read_pixels({});
        EXPECT_TRUE(img.ok());
        return *img;
    }
};

TEST_P(composite_pass_test, three_layers_composite_into_the_whole_frame_on_the_cpu_and_on_the_device) {
    const image_rgba8 whole = draw_field(1, ~0u);
    std::vector<depth_frame> layers(3);
    std::size_t differ = 0;
    for (std::uint32_t k = 0; k < 3; ++k) {
        const image_rgba8 alone = draw_field(3, k, &layers[k]);
        EXPECT_EQ(layers[k].colour, alone.pixels);
        differ += alone.pixels != whole.pixels;
        std::size_t drawn = 0;
        for (float d : layers[k].depth) drawn += d < 1.0f;
        EXPECT_GT(drawn, std::size_t(size) * size / 10) << "layer " << k << " draws a good part of the frame";
        EXPECT_LT(drawn, std::size_t(size) * size) << "and leaves some of it clear";
    }
    EXPECT_EQ(differ, 3u) << "no layer alone is the frame";
    auto cpu = depth_composite(layers);
    ASSERT_TRUE(cpu.ok()) << cpu.err().message;
    EXPECT_EQ(cpu->colour, whole.pixels);

    auto pass = composite_pass::create(*b, composite_pass::mode::depth, 3, size, size);
    ASSERT_TRUE(pass.ok()) << pass.err().message;
    (*pass)->clear_color = clear;
    for (std::uint32_t k = 0; k < 3; ++k) ASSERT_TRUE((*pass)->set_layer(k, layers[k]).ok());
    EXPECT_EQ(composite_on_device(std::move(*pass)).pixels, whole.pixels);
    // The device's depth is the composited depth too.
    auto depth = read_depth_frame(*b);
    ASSERT_TRUE(depth.ok());
    EXPECT_EQ(depth->depth, cpu->depth);
    EXPECT_TRUE(errors.empty()) << errors.front();
}

TEST_P(composite_pass_test, tiles_of_a_frame_are_put_together_where_they_belong) {
    const image_rgba8 whole = draw_field(1, ~0u);
    auto pass = composite_pass::create(*b, composite_pass::mode::tiles, 3, size, size);
    ASSERT_TRUE(pass.ok()) << pass.err().message;
    for (std::uint32_t k = 0; k < 3; ++k) {
        const tile_rect& r = (*pass)->tiles()[k];
        image_rgba8 tile{r.width, r.height, {}};
        for (std::uint32_t y = 0; y < r.height; ++y)
            for (std::uint32_t x = 0; x < r.width * 4; ++x) tile.pixels.push_back(whole.pixels[((r.y + y) * size + r.x) * 4 + x]);
        ASSERT_TRUE((*pass)->set_tile(k, tile).ok());
    }
    image_rgba8 wrong{5, 5, std::vector<std::uint8_t>(100)};
    auto refused = (*pass)->set_tile(1, wrong);
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.err().message.find("tile 1 is 5x5"), std::string::npos) << refused.err().message;
    EXPECT_FALSE((*pass)->set_layer(0, {}).ok()) << "a tile pass takes no layers";
    EXPECT_EQ(composite_on_device(std::move(*pass)).pixels, whole.pixels);
    EXPECT_TRUE(errors.empty()) << errors.front();
}

INSTANTIATE_TEST_SUITE_P(backends, composite_pass_test, ::testing::ValuesIn(headless_cases()),
                         [](const auto& info) { return info.param.label(); });

}  // namespace
}  // namespace pace::test
