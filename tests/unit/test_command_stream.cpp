#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pace/stream/barrier.hpp"
#include "pace/stream/command_io.hpp"
#include "pace/stream/command_stream.hpp"

namespace pace {
namespace {

command_stream sample_stream() {
    command_stream s;
    const std::byte instance_data[] = {std::byte{0x00}, std::byte{0x7f}, std::byte{0x80}, std::byte{0xff}};
    s.update_buffer({.buffer = {3, 1}, .offset = 64, .data = s.add_data(instance_data)});
    s.begin_pass({.target = {}, .clear_flags = clear_color_bit | clear_depth_bit,
                  .clear_color = {0.1f, 0.2f, 0.3f, 1.0f}, .clear_depth = 1.0f, .label = s.add_text("world pass")});
    s.set_viewport({.x = 0, .y = 0, .width = 640, .height = 480});
    s.bind_pipeline({.pipeline = {0, 2}});
    s.bind_vertex_buffer({.stream = 0, .buffer = {1, 1}, .offset = 0});
    s.bind_index_buffer({.buffer = {2, 1}, .offset = 12, .format = 1});
    s.bind_parameters({.parameters = {4, 7}});
    s.bind_instances({.buffer = {3, 1}, .offset = 0});
    s.draw_indexed({.index_count = 36, .first_index = 6, .base_vertex = -2, .instance_count = 10, .first_instance = 4});
    s.debug_group_begin({.label = s.add_text("group")});
    s.debug_group_end({});
    s.timestamp({.query = 3});
    s.end_pass({});
    return s;
}

TEST(command_stream, counts_draws_instances_triangles_and_state_changes) {
    const command_stream s = sample_stream();
    EXPECT_EQ(s.command_count(), 13u);
    EXPECT_EQ(s.counts().draws, 1u);
    EXPECT_EQ(s.counts().instances, 10u);
    EXPECT_EQ(s.counts().triangles, 120u);
    EXPECT_EQ(s.counts().state_changes(), 5u);
    EXPECT_EQ(s.counts().of(command_type::bind_pipeline), 1u);
}

TEST(command_stream, dispatch_visits_commands_in_order_with_their_values) {
    const command_stream s = sample_stream();
    std::vector<command_type> order;
    std::int32_t base_vertex = 0;
    std::string label;
    dispatch(s, [&](const auto& c) {
        order.push_back(c.type);
        if constexpr (std::is_same_v<std::decay_t<decltype(c)>, draw_indexed_cmd>) base_vertex = c.base_vertex;
        if constexpr (std::is_same_v<std::decay_t<decltype(c)>, begin_pass_cmd>) label = std::string(s.text(c.label));
    });
    ASSERT_EQ(order.size(), 13u);
    EXPECT_EQ(order.front(), command_type::update_buffer);
    EXPECT_EQ(order.back(), command_type::end_pass);
    EXPECT_EQ(base_vertex, -2);
    EXPECT_EQ(label, "world pass");
}

TEST(command_stream, hash_changes_when_any_field_or_blob_byte_changes) {
    const std::uint64_t h = sample_stream().hash();
    EXPECT_EQ(sample_stream().hash(), h);
    command_stream a = sample_stream();
    a.timestamp({.query = 4});
    EXPECT_NE(a.hash(), h);
    command_stream b;
    b.debug_group_begin({.label = b.add_text("a")});
    command_stream c;
    c.debug_group_begin({.label = c.add_text("b")});
    EXPECT_NE(b.hash(), c.hash());
}

TEST(command_stream, text_dump_parses_back_to_the_same_hash) {
    const command_stream s = sample_stream();
    const std::string text = to_text(s);
    auto parsed = parse_text(text);
    ASSERT_TRUE(parsed.ok()) << parsed.err().message;
    EXPECT_EQ(parsed->hash(), s.hash());
    EXPECT_EQ(to_text(*parsed), text);
    EXPECT_NE(text.find("label=\"world pass\""), std::string::npos);
    EXPECT_NE(text.find("data=x:007f80ff"), std::string::npos);
    EXPECT_NE(text.find("clear_color=0.100000001,0.200000003,0.300000012,1"), std::string::npos);
}

// The GPU-work commands: dumped, parsed back and hashed like every other command.
command_stream gpu_stream() {
    command_stream s;
    s.fill_buffer({.buffer = {5, 1}, .offset = 16, .size = 64, .value = 0xffffffffu});
    s.barrier({.before = access::transfer, .after = access::compute_read | access::compute_write});
    s.bind_compute_pipeline({.pipeline = {6, 1}});
    s.bind_storage({.slot = 3, .buffer = {5, 1}, .offset = 256, .size = 512});
    s.dispatch({.x = 4, .y = 2, .z = 1});
    s.dispatch_indirect({.buffer = {5, 1}, .offset = 12});
    s.barrier({.before = access::compute_write, .after = access::indirect | access::graphics_read});
    s.begin_pass({});
    s.bind_storage({.slot = 0, .buffer = {5, 1}});
    s.draw_indexed_indirect({.buffer = {5, 1}, .offset = 40, .draw_count = 3, .stride = 32});
    s.draw_indexed_indirect_count({.buffer = {5, 1}, .offset = 0, .count_buffer = {7, 2}, .count_offset = 8, .max_draws = 9});
    s.end_pass({});
    return s;
}

TEST(command_stream, gpu_work_commands_dump_parse_and_hash_like_the_others) {
    const command_stream s = gpu_stream();
    EXPECT_EQ(s.command_count(), 12u);
    const std::string text = to_text(s);
    auto parsed = parse_text(text);
    ASSERT_TRUE(parsed.ok()) << parsed.err().message;
    EXPECT_EQ(parsed->hash(), s.hash());
    EXPECT_EQ(to_text(*parsed), text);
    EXPECT_NE(text.find("dispatch x=4 y=2 z=1"), std::string::npos) << text;
    EXPECT_NE(text.find("draw_indexed_indirect_count buffer=5:1 offset=0 count_buffer=7:2 count_offset=8 max_draws=9"),
              std::string::npos)
        << text;
    command_stream other = gpu_stream();
    other.barrier({.before = access::compute_write, .after = access::vertex_input});
    EXPECT_NE(other.hash(), s.hash());
    EXPECT_EQ(access::to_string(access::compute_write | access::indirect), "compute_write|indirect");
    EXPECT_EQ(access::to_string(0), "none");
    EXPECT_EQ(access::to_string(1u << 12), "unknown");
}

TEST(command_stream, replay_through_the_dispatcher_gives_the_same_hash) {
    const command_stream s = sample_stream();
    command_stream copy;
    replay(s, copy);
    EXPECT_EQ(copy.hash(), s.hash());
    EXPECT_EQ(copy.counts().draws, s.counts().draws);
}

TEST(command_stream, append_rebases_blobs) {
    command_stream a;
    a.debug_group_begin({.label = a.add_text("first")});
    command_stream b = sample_stream();
    a.append(b);
    EXPECT_EQ(a.command_count(), 14u);
    std::vector<std::string> labels;
    dispatch(a, [&](const auto& c) {
        if constexpr (std::is_same_v<std::decay_t<decltype(c)>, begin_pass_cmd>) labels.emplace_back(a.text(c.label));
    });
    ASSERT_EQ(labels.size(), 1u);
    EXPECT_EQ(labels[0], "world pass");
}

TEST(command_stream, parse_errors_name_the_line_and_the_problem) {
    auto unknown = parse_text("end_pass\nfrobnicate x=1\n");
    ASSERT_FALSE(unknown.ok());
    EXPECT_EQ(unknown.err().message, "line 2: unknown command 'frobnicate'");
    auto bad_value = parse_text("timestamp query=abc\n");
    ASSERT_FALSE(bad_value.ok());
    EXPECT_EQ(bad_value.err().message, "line 1: bad value for 'query': abc");
    auto missing = parse_text("set_viewport x=0 y=0 width=1\n");
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.err().message, "line 1: missing field 'height'");
    auto extra = parse_text("end_pass now=1\n");
    ASSERT_FALSE(extra.ok());
    EXPECT_EQ(extra.err().message, "line 1: unexpected 'now=1'");
}

TEST(command_stream, file_round_trip_keeps_the_hash) {
    const auto path = std::filesystem::temp_directory_path() / "pace_stream_roundtrip.bin";
    const command_stream s = sample_stream();
    ASSERT_TRUE(save_stream(s, path).ok());
    auto loaded = load_stream(path);
    ASSERT_TRUE(loaded.ok()) << loaded.err().message;
    EXPECT_EQ(loaded->hash(), s.hash());
    std::filesystem::remove(path);
}

TEST(command_stream, corrupt_or_missing_files_are_refused_with_a_reason) {
    const auto dir = std::filesystem::temp_directory_path();
    EXPECT_EQ(load_stream(dir / "pace_no_such_stream.bin").err().code, log_code::file_not_found);
    const auto junk = dir / "pace_junk_stream.bin";
    std::ofstream(junk) << "definitely not a stream";
    auto r = load_stream(junk);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.err().message.find("not a Pace command stream file"), std::string::npos);

    // A valid file whose first command type is overwritten.
    const auto bad = dir / "pace_bad_type_stream.bin";
    ASSERT_TRUE(save_stream(sample_stream(), bad).ok());
    {
        std::fstream f(bad, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(8 + 16);
        const std::uint16_t t = 999;
        f.write(reinterpret_cast<const char*>(&t), 2);
    }
    auto typed = load_stream(bad);
    ASSERT_FALSE(typed.ok());
    EXPECT_NE(typed.err().message.find("unknown type 999"), std::string::npos);
    std::filesystem::remove(junk);
    std::filesystem::remove(bad);
}

}  // namespace
}  // namespace pace
