#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pace/assets/obj_import.hpp"
#include "test_helpers.hpp"

namespace pace {
namespace {

namespace fs = std::filesystem;

using test::temp_dir;  // a fresh folder for one test

constexpr const char* two_material_quad = R"(mtllib quad.mtl
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
vn 0 0 1
vt 0 0
vt 1 0
vt 1 1
vt 0 1
usemtl red
f 1/1/1 2/2/1 3/3/1
usemtl blue
f 1/1/1 3/3/1 4/4/1
)";

constexpr const char* quad_mtl = R"(newmtl red
Kd 1 0 0
newmtl blue
Kd 0 0 1
d 0.5
)";

TEST(obj_import, reads_positions_normals_uvs_and_one_submesh_per_material) {
    temp_dir dir;
    dir.write("quad.mtl", quad_mtl);
    auto mesh = import_obj(dir.write("quad.obj", two_material_quad));
    ASSERT_TRUE(mesh.ok()) << mesh.err().message;
    EXPECT_EQ(mesh->positions.size(), 4u);  // shared corners de-duplicated
    EXPECT_EQ(mesh->normals.size(), 4u);
    EXPECT_EQ(mesh->uvs.size(), 4u);
    ASSERT_EQ(mesh->submeshes.size(), 2u);
    ASSERT_EQ(mesh->materials.size(), 2u);
    EXPECT_EQ(mesh->materials[mesh->submeshes[0].material].name, "red");
    EXPECT_EQ(mesh->materials[mesh->submeshes[1].material].name, "blue");
    EXPECT_FLOAT_EQ(mesh->materials[1].diffuse.b, 1.0f);
    EXPECT_FLOAT_EQ(mesh->materials[1].diffuse.a, 0.5f);
    EXPECT_EQ(mesh->submeshes[1].first_index, 3u);
    EXPECT_EQ(mesh->submeshes[1].index_count, 3u);
    EXPECT_FLOAT_EQ(mesh->normals[0].z, 1.0f);
    const glm::vec2 uv = mesh->uvs[mesh->indices[2]];
    EXPECT_FLOAT_EQ(uv.x, 1.0f);
    EXPECT_FLOAT_EQ(uv.y, 1.0f);
}

TEST(obj_import, polygons_are_triangulated_and_a_default_material_is_made) {
    auto mesh = import_obj_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n", "", "quad.obj");
    ASSERT_TRUE(mesh.ok()) << mesh.err().message;
    EXPECT_EQ(mesh->indices.size(), 6u);
    ASSERT_EQ(mesh->materials.size(), 1u);
    EXPECT_EQ(mesh->materials[0].name, "default");
    EXPECT_TRUE(mesh->normals.empty());
}

TEST(obj_import, uploads_into_the_scene_database_with_bounds) {
    test::world w;
    auto data = import_obj_text("v -1 0 0\nv 1 0 0\nv 0 2 0\nf 1 2 3\n", "", "tri.obj");
    ASSERT_TRUE(data.ok());
    const material_handle m = w.make_material("m");
    auto mesh = w.db.add_mesh(*data, std::vector<material_handle>{m});
    ASSERT_TRUE(mesh.ok()) << mesh.err().message;
    const pace::mesh* uploaded = w.db.get(*mesh);
    ASSERT_NE(uploaded, nullptr);
    EXPECT_EQ(uploaded->format.strides[0], 12u);
    for (const glm::vec3& p : data->positions) EXPECT_LE(glm::length(p - uploaded->bounds.center), uploaded->bounds.radius + 1e-5f);
}

TEST(obj_import, missing_file_names_the_path) {
    auto r = import_obj("/nonexistent/dir/model.obj");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.err().code, log_code::file_not_found);
    EXPECT_EQ(r.err().message, "/nonexistent/dir/model.obj: cannot open the OBJ: no such file");
}

TEST(obj_import, face_past_the_last_vertex_names_file_and_line) {
    auto r = import_obj_text("# comment\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 7\n", "", "bad.obj");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.err().code, log_code::parse_error);
    EXPECT_EQ(r.err().message, "bad.obj:6: face refers to vertex 7 but the file defines 3");
}

TEST(obj_import, bad_normal_and_negative_indices_are_caught) {
    auto n = import_obj_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n", "", "n.obj");
    ASSERT_FALSE(n.ok());
    EXPECT_EQ(n.err().message, "n.obj:5: face refers to normal 2 but the file defines 1");
    auto neg = import_obj_text("v 0 0 0\nv 1 0 0\nf -1 -2 -3\nv 0 1 0\n", "", "neg.obj");
    ASSERT_FALSE(neg.ok());
    EXPECT_EQ(neg.err().message, "neg.obj:3: face refers to vertex -3 but only 2 are defined before it");
}

TEST(obj_import, file_without_faces_is_refused) {
    auto r = import_obj_text("v 0 0 0\nv 1 0 0\n", "", "points.obj");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.err().message, "points.obj: no triangles");
}

TEST(obj_import, binary_garbage_is_refused_without_crashing) {
    std::string junk;
    for (int i = 0; i < 4096; ++i) junk.push_back(static_cast<char>((i * 7919) & 0xff));
    auto r = import_obj_text(junk, "", "junk.obj");
    EXPECT_FALSE(r.ok());
}

}  // namespace
}  // namespace pace
