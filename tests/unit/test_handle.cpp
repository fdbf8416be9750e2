#include <gtest/gtest.h>

#include "pace/device/backend_registry.hpp"
#include "pace/base/handle.hpp"
#include "test_helpers.hpp"

namespace pace {
namespace {

using int_handle = handle<struct int_tag>;

TEST(handle_pool, live_handle_reaches_its_value) {
    handle_pool<int, int_tag> pool;
    const int_handle h = pool.insert(42);
    ASSERT_EQ(pool.state(h), handle_state::live);
    EXPECT_EQ(*pool.get(h), 42);
    EXPECT_EQ(pool.size(), 1u);
}

TEST(handle_pool, erased_handle_is_stale_and_not_dereferenced) {
    handle_pool<int, int_tag> pool;
    const int_handle h = pool.insert(1);
    ASSERT_TRUE(pool.erase(h));
    EXPECT_EQ(pool.state(h), handle_state::stale);
    EXPECT_EQ(pool.get(h), nullptr);
    EXPECT_FALSE(pool.erase(h));
}

TEST(handle_pool, reused_slot_bumps_generation_so_old_handle_stays_stale) {
    handle_pool<int, int_tag> pool;
    const int_handle old = pool.insert(1);
    pool.erase(old);
    const int_handle fresh = pool.insert(2);
    EXPECT_EQ(fresh.index, old.index);
    EXPECT_NE(fresh.generation, old.generation);
    EXPECT_EQ(pool.state(old), handle_state::stale);
    EXPECT_EQ(*pool.get(fresh), 2);
}

TEST(handle_pool, default_and_out_of_range_handles_are_invalid) {
    handle_pool<int, int_tag> pool;
    EXPECT_EQ(pool.state(int_handle{}), handle_state::invalid);
    EXPECT_EQ(pool.state(int_handle{7, 1}), handle_state::invalid);
}

TEST(null_backend, destroyed_buffer_is_reported_stale) {
    auto b = make_null_backend();
    const std::byte bytes[16]{};
    const buffer_handle h = *b->create_buffer({.name = "b", .initial_data = bytes});
    ASSERT_TRUE(b->destroy(h).ok());
    const status s = b->update_buffer(h, 0, bytes);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.err().code, log_code::stale_handle);
    EXPECT_EQ(b->destroy(h).err().code, log_code::stale_handle);
}

// The null backend behind the validating layer, as make_backend gives it with validate on.
std::unique_ptr<backend> validated_null() {
    auto made = make_backend("null", {.validate = true});
    return made ? std::move(*made) : nullptr;
}

TEST(validated_null_backend, executing_a_stream_with_a_stale_handle_fails_and_counts) {
    test::log_capture logs;
    auto b = validated_null();
    const buffer_handle h = *b->create_buffer({.name = "b", .size = 64});
    ASSERT_TRUE(b->destroy(h).ok());
    command_stream s;
    s.begin_pass({});
    s.bind_vertex_buffer({.buffer = h});
    s.end_pass({});
    const status st = b->execute(s);
    ASSERT_FALSE(st.ok());
    EXPECT_EQ(st.err().code, log_code::stale_handle);
    EXPECT_EQ(b->counters().errors, 1u);
    EXPECT_TRUE(logs.saw(log_code::stale_handle));
}

TEST(validated_null_backend, update_past_the_end_is_out_of_range) {
    auto b = validated_null();
    const buffer_handle h = *b->create_buffer({.name = "b", .size = 16});
    const std::byte bytes[8]{};
    EXPECT_TRUE(b->update_buffer(h, 8, bytes).ok());
    const status past = b->update_buffer(h, 12, bytes);
    EXPECT_EQ(past.err().code, log_code::out_of_range);
    EXPECT_EQ(past.err().message, "update_buffer 'b': 8 bytes at 12 exceed its 16");
    EXPECT_EQ(b->create_buffer({.name = "empty"}).err().message, "buffer 'empty': size is 0");
}

TEST(validated_null_backend, parameter_block_limits_are_enforced) {
    auto b = validated_null();
    parameter_block_desc big{.name = "big"};
    big.constants.resize(parameter_block_desc::max_constants + 1);
    EXPECT_EQ(b->create_parameter_block(big).err().message, "parameter block 'big': constants over 256 bytes");
    const std::uint8_t white[4] = {255, 255, 255, 255};
    const texture_handle t = *b->create_texture({.name = "t", .width = 1, .height = 1, .pixels = std::as_bytes(std::span(white))});
    parameter_block_desc many{.name = "many"};
    many.textures.assign(parameter_block_desc::max_textures + 1, texture_binding{t, {}});
    EXPECT_EQ(b->create_parameter_block(many).err().message, "parameter block 'many': more than 8 textures");
    many.textures.resize(parameter_block_desc::max_textures);
    EXPECT_TRUE(b->create_parameter_block(many).ok());
}

TEST(scene_database, removed_mesh_is_stale_and_instance_submits_nothing) {
    test::log_capture logs;
    test::world w;
    const material_handle m = w.make_material("m");
    const mesh_handle mesh = w.make_mesh({m});
    ASSERT_TRUE(w.db.remove(mesh).ok());
    EXPECT_EQ(w.db.state(mesh), handle_state::stale);
    submission_list list;
    EXPECT_FALSE(list.submit(w.db, instance(mesh, glm::mat4(1.0f))));
    EXPECT_EQ(list.jobs().size(), 0u);
    EXPECT_TRUE(logs.saw(log_code::stale_handle));
    EXPECT_EQ(w.db.remove(mesh).err().code, log_code::stale_handle);
}

}  // namespace
}  // namespace pace
