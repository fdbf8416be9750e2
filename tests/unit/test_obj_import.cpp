#include <gtest/gtest.h>

#include <cmath>

#include <filesystem>
#include <fstream>

#include "pace/assets/obj_import.hpp"
#include "pace/base/budget.hpp"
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

TEST(obj_import, a_byte_order_mark_is_not_part_of_the_first_line) {
    auto mesh = import_obj_text("\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "", "bom.obj");
    ASSERT_TRUE(mesh.ok()) << mesh.err().message;
    EXPECT_EQ(mesh->positions.size(), 3u);
    EXPECT_EQ(mesh->positions[0], glm::vec3(0.0f));
}

// "v X Y 0\n", built by appending (GCC 12 warns falsely on "v " + std::to_string(...)).
std::string vertex_line(double x, double y) {
    std::string line = "v ";
    line += std::to_string(x);
    line += ' ';
    line += std::to_string(y);
    line += " 0\n";
    return line;
}
std::string corner(int i) {
    std::string c(1, ' ');
    c += std::to_string(i);
    return c;
}

// The area a mesh's triangles cover in the z = 0 plane.
float covered_area(const mesh_data& m) {
    float area = 0.0f;
    for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
        area += std::fabs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)) / 2.0f;
    }
    return area;
}

TEST(obj_import, convex_polygons_are_fans_and_concave_ones_are_clipped_into_ears_that_cover_them) {
    // A regular hexagon of radius 1: area 3 sqrt(3) / 2, four triangles.
    std::string hex;
    for (int i = 0; i < 6; ++i)
        hex += vertex_line(std::cos(i * 1.0471975511965976), std::sin(i * 1.0471975511965976));
    auto h = import_obj_text(hex + "f 1 2 3 4 5 6\n", "", "hexagon.obj");
    ASSERT_TRUE(h.ok()) << h.err().message;
    EXPECT_EQ(h->indices.size(), 12u);
    EXPECT_NEAR(covered_area(*h), 2.598076f, 1e-4f);
    // An arrow head, concave at its notch (1, 1): area 2, three triangles; a fan from its first
    // corner would cover 4.
    auto a = import_obj_text("v 0 0 0\nv 2 1 0\nv 0 2 0\nv 1 1 0\nv -1 1 0\nf 1 2 3 4 5\n", "", "arrow.obj");
    ASSERT_TRUE(a.ok()) << a.err().message;
    EXPECT_EQ(a->indices.size(), 9u);
    // The outline's own area (shoelace): corners (0,0) (2,1) (0,2) (1,1) (-1,1).
    EXPECT_NEAR(covered_area(*a), 2.0f, 1e-5f);
}

TEST(obj_import, a_face_of_more_than_255_corners_is_refused_with_its_line) {
    std::string obj, face = "f";
    for (int i = 0; i < 300; ++i) {
        obj += vertex_line(std::cos(i * 0.0209), std::sin(i * 0.0209));
        face += corner(i + 1);
    }
    auto r = import_obj_text(obj + face + "\n", "", "many.obj");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.err().message.find("many.obj:301: a face of 300 corners (at most 255)"), std::string::npos) << r.err().message;
}

TEST(obj_import, concave_stars_are_triangulated_into_triangles_that_cover_them) {
    for (int n : {8, 64, 200, 254}) {
        std::string obj, face = "f";
        float area = 0.0f;  // the outline's own (shoelace)
        for (int i = 0; i < n; ++i) {
            const double a = 6.283185307179586 * i / n, r = i % 2 ? 0.5 : 1.0;
            const double b = 6.283185307179586 * (i + 1) / n, q = (i + 1) % 2 ? 0.5 : 1.0;
            area += float(r * std::cos(a) * q * std::sin(b) - q * std::cos(b) * r * std::sin(a)) / 2.0f;
            obj += vertex_line(r * std::cos(a), r * std::sin(a));
            face += corner(i + 1);
        }
        auto star = import_obj_text(obj + face + "\n", "", "star.obj");
        ASSERT_TRUE(star.ok()) << star.err().message;
        EXPECT_EQ(star->indices.size(), 3u * std::size_t(n - 2)) << n;
        EXPECT_NEAR(covered_area(*star), area, 1e-3f) << n;
    }
}

TEST(obj_import, an_mtl_of_more_than_1024_materials_is_refused_before_it_is_parsed) {
    std::string mtl;
    for (int i = 0; i < 1025; ++i) mtl += "newmtl m\n";
    auto r = import_obj_text("mtllib a.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", mtl, "flood.obj");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.err().message.find(":1025: more than 1024 materials"), std::string::npos) << r.err().message;
}

TEST(obj_import, a_mesh_of_no_extent_is_refused) {
    auto r = import_obj_text("v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n", "", "point.obj");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.err().message.find("point.obj: the mesh has no extent"), std::string::npos) << r.err().message;
}

TEST(obj_import, what_the_parse_will_hold_is_charged_to_the_budget_before_it_is_parsed) {
    std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    for (int i = 0; i < 10000; ++i) obj += "f 1 2 3\n";
    ASSERT_TRUE(import_obj_text(obj, "", "faces.obj").ok());
    set_memory_budget(1u << 20);  // 30,000 corners at about 140 bytes each do not fit in 1 MiB
    auto r = import_obj_text(obj, "", "faces.obj");
    set_memory_budget(0);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.err().code, log_code::over_budget);
    EXPECT_NE(r.err().message.find("faces.obj: its 30000 face corners and 3 vertices parsed would take"), std::string::npos)
        << r.err().message;
}

}  // namespace
}  // namespace pace
