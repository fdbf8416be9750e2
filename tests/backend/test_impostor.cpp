// Impostors against their meshes: seen from a baked direction (around the axis, or from a row
// of views above the horizon), framed as the bake framed it, the impostor of the shaded box
// (six colours, so a wrong view or a flip shows) gives the box's own lambert image, within the
// shaded tolerance (2/255, 0.1% of pixels).
#include <cmath>
#include <numbers>

#include "backend_fixture.hpp"
#include "pace/assets/impostor_bake.hpp"
#include "pace/frame/instance.hpp"
#include "pace/frame/renderer.hpp"
#include "pace/scenes/pacemark_scene.hpp"

namespace pace::test {
namespace {

struct framed_views {
    image_rgba8 mesh, impostor;
};

framed_views draw_both(backend& b, float azimuth_degrees, std::string& error, float elevation_degrees = 0.0f) {
    const mesh_data box = pacemark::make_shaded_box();
    // Three rows of views 12 degrees apart: the elevated view is the third row's.
    auto atlas = impostor_atlas::bake(
        b, box, {.views = 8, .elevations = 3, .elevation_step = glm::radians(12.0f), .tile_width = 64, .tile_height = 64});
    if (!atlas) {
        error = atlas.err().message;
        return {};
    }
    const glm::vec3 light = glm::normalize(glm::vec3(0.3f, 0.5f, 1.0f));
    const float ambient = 0.25f;
    scene_database db(b);
    std::vector<pipeline_handle> pipelines;
    std::vector<parameter_block_handle> blocks;
    const pipeline_handle lambert = *b.create_pipeline(
        {.name = "lambert", .program = "lambert",
         .format = interleaved_format(box).with_only({vertex_semantic::position, vertex_semantic::normal})});
    const pipeline_handle impostor = *b.create_pipeline(atlas->pipeline());
    pipelines = {lambert, impostor};
    std::vector<material_handle> faces;
    for (const material_data& md : box.materials) {
        parameter_block_desc pd{.name = md.name};
        const glm::vec4 constants[2] = {md.diffuse, glm::vec4(light, ambient)};
        pd.set_constants(constants);
        blocks.push_back(*b.create_parameter_block(pd));
        faces.push_back(*db.add_material({.name = md.name, .passes = {{lambert, blocks.back()}}}));
    }
    std::vector<material_handle> per_submesh;
    for (const submesh_data& sm : box.submeshes) per_submesh.push_back(faces[sm.material]);
    const mesh_handle mesh = *db.add_mesh(box, per_submesh);
    blocks.push_back(*b.create_parameter_block(atlas->parameters(light, ambient)));
    const material_handle quad_material = *db.add_material({.name = "impostor", .passes = {{impostor, blocks.back()}}});
    const mesh_handle quad = *db.add_mesh(atlas->quad(), std::span(&quad_material, 1));

    // The bake's framing: orthographic, the quad's extent filling the 64x64 target.
    const std::vector<glm::vec3>& corners = atlas->quad().positions;
    const float half_width = corners[1].x, lo = corners[0].y, hi = corners[2].y, centre = atlas->centre_height();
    const float a = glm::radians(azimuth_degrees), e = glm::radians(elevation_degrees);
    const glm::vec3 axis(0.0f, centre, 0.0f);
    framed_views out;
    for (image_rgba8* into : {&out.mesh, &out.impostor}) {
        renderer r(b, db);
        auto pass = std::make_unique<default_pass>("world");
        pass->clear_color = {0.1f, 0.1f, 0.1f, 1.0f};
        pass->camera.look_at(axis + glm::vec3(std::sin(a) * std::cos(e), std::sin(e), std::cos(a) * std::cos(e)) * 4.0f, axis);
        pass->camera.set_orthographic(-half_width, half_width, lo, hi, 0.5f, 8.0f);
        r.add_pass(std::move(pass));
        (void)r.submit(instance(into == &out.mesh ? mesh : quad, glm::mat4(1.0f)));
        if (status st = r.render(); !st) {
            error = st.err().message;
            break;
        }
        auto img = b.read_pixels({});
        if (!img) {
            error = img.err().message;
            break;
        }
        *into = *img;
    }
    (void)b.finish();
    for (parameter_block_handle p : blocks) (void)b.destroy(p);
    for (pipeline_handle p : pipelines) (void)b.destroy(p);
    return out;
}

void expect_alike(const framed_views& v) {
    ASSERT_EQ(v.mesh.width, size);
    ASSERT_EQ(v.impostor.width, size);
    std::uint32_t differing = 0, covered = 0;
    for (std::uint32_t y = 0; y < size; ++y)
        for (std::uint32_t x = 0; x < size; ++x) {
            const rgba8 m = v.mesh.at(x, y), i = v.impostor.at(x, y);
            differing += !near(i, m, 2);
            covered += m != v.mesh.at(0, 0);
        }
    EXPECT_GT(covered, size * size / 4) << "the box covers a good part of the view";
    EXPECT_LE(differing, size * size / 1000) << differing << " pixels differ by more than 2/255";
}

TEST_P(backend_test, an_impostor_seen_from_the_front_gives_its_meshs_image) {
    std::string error;
    const framed_views v = draw_both(*b, 0.0f, error);
    ASSERT_TRUE(error.empty()) << error;
    expect_alike(v);
}

TEST_P(backend_test, an_impostor_seen_from_24_degrees_above_gives_its_meshs_image) {
    std::string error;
    const framed_views v = draw_both(*b, 45.0f, error, 24.0f);
    ASSERT_TRUE(error.empty()) << error;
    expect_alike(v);
}

TEST_P(backend_test, an_impostor_seen_from_90_degrees_gives_its_meshs_image) {
    std::string error;
    const framed_views v = draw_both(*b, 90.0f, error);
    ASSERT_TRUE(error.empty()) << error;
    expect_alike(v);
}

}  // namespace
}  // namespace pace::test
