#include <gtest/gtest.h>

#include "pace/frame/instance.hpp"
#include "test_helpers.hpp"

namespace pace {
namespace {

TEST(instance_record, holds_the_rows_of_an_affine_matrix_and_gives_it_back) {
    const glm::mat4 m = glm::scale(glm::rotate(test::at(1, 2, 3), 0.7f, glm::vec3(0, 1, 0)), glm::vec3(2.0f));
    const instance_record r = make_instance_record(m, 0x11223344u);
    EXPECT_FLOAT_EQ(r.rows[0].w, 1.0f);  // translation in the rows' last column
    EXPECT_FLOAT_EQ(r.rows[1].w, 2.0f);
    EXPECT_FLOAT_EQ(r.rows[2].w, 3.0f);
    EXPECT_EQ(r.tint, 0x11223344u);
    const glm::mat4 back = to_matrix(r);
    for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row) EXPECT_FLOAT_EQ(back[c][row], m[c][row]) << c << "," << row;
}

TEST(instance_record, of_position_rotation_and_scale_equals_the_matrix_of_them) {
    const glm::vec3 p{4, -1, 2};
    const glm::quat q = glm::angleAxis(1.1f, glm::normalize(glm::vec3(0.2f, 1.0f, 0.1f)));
    const instance_record r = make_instance_record(p, q, 1.5f, white_tint);
    const glm::mat4 want = glm::translate(glm::mat4(1.0f), p) * glm::mat4_cast(q) * glm::scale(glm::mat4(1.0f), glm::vec3(1.5f));
    const glm::mat4 got = to_matrix(r);
    for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row) EXPECT_NEAR(got[c][row], want[c][row], 1e-5f) << c << "," << row;
}

TEST(instance_record, tints_pack_to_rgba8_with_red_lowest_and_round_trip) {
    EXPECT_EQ(pack_tint({1, 0, 0, 1}), 0xff0000ffu);
    EXPECT_EQ(pack_tint({0, 0, 1, 0}), 0x00ff0000u);
    EXPECT_EQ(pack_tint({2, -1, 0.5f, 1}), 0xff8000ffu);  // clamped, rounded to nearest
    for (std::uint32_t t : {0u, 0x80402010u, 0xffffffffu}) EXPECT_EQ(pack_tint(unpack_tint(t)), t);
}

TEST(instance_record, an_instance_carries_its_tint_into_the_list) {
    test::world w;
    const mesh_handle m = w.make_mesh({w.make_material("a")});
    submission_list list;
    instance tinted(m, test::at(0, 0, -5), {}, 0xff00ff00u);
    ASSERT_TRUE(list.submit(w.db, tinted));
    ASSERT_TRUE(list.submit(w.db, instance(m, test::at(0, 0, -6))));
    ASSERT_EQ(list.records().size(), 2u);
    EXPECT_EQ(list.records()[0].tint, 0xff00ff00u);
    EXPECT_EQ(list.records()[1].tint, white_tint);
}

}  // namespace
}  // namespace pace
