// The validating layer: each mistake in a call or a stream is reported with its own code, and the
// backend under it only ever sees a valid, balanced stream (the null backend under it reports
// nothing of its own).
#include <gtest/gtest.h>

#include "pace/stream/barrier.hpp"
#include "pace/device/null_backend.hpp"
#include "pace/device/pass_constants.hpp"
#include "pace/frame/render_queue.hpp"
#include "pace/device/validating_backend.hpp"
#include "test_helpers.hpp"

namespace pace {
namespace {

struct validated {
    test::log_capture logs;
    backend* inner = nullptr;
    std::unique_ptr<backend> b;
    buffer_handle vertices, indices, instances, dynamic;
    pipeline_handle pipeline;

    validated() {
        auto n = make_null_backend();
        inner = n.get();
        b = make_validating_backend(std::move(n), {.default_width = 64, .default_height = 32});
        const std::byte bytes[96]{};
        vertices = *b->create_buffer({.name = "vertices", .initial_data = bytes});
        indices = *b->create_buffer({.name = "indices", .kind = buffer_kind::index, .size = 24});  // 6 u32 indices
        instances = *b->create_buffer({.name = "instances", .kind = buffer_kind::instance, .size = 2 * instance_stride});
        dynamic = *b->create_buffer({.name = "ring", .usage = buffer_usage::dynamic_discardable, .size = 64});
        pipeline = *b->create_pipeline({.name = "p", .program = "flat_color"});
    }
    // A pass with everything bound for a draw.
    void open(command_stream& s) {
        s.begin_pass({});
        s.bind_pipeline({.pipeline = pipeline});
        s.bind_vertex_buffer({.buffer = vertices});
        s.bind_index_buffer({.buffer = indices, .format = std::uint32_t(index_type::u32)});
        s.bind_instances({.buffer = instances});
    }
    // Runs a frame; the codes the layer reported, in order. The inner backend must see no mistake.
    std::vector<log_code> run(const command_stream& s) {
        logs.entries.clear();
        (void)b->execute(s);
        std::vector<log_code> codes;
        for (const auto& e : logs.entries)
            if (e.level == log_level::error) codes.push_back(e.code);
        EXPECT_EQ(inner->counters().errors, 0u) << "the inner backend met a mistake the layer let through";
        return codes;
    }
};

using codes = std::vector<log_code>;

TEST(validating_backend, a_valid_frame_passes_untouched) {
    validated v;
    command_stream s;
    v.open(s);
    s.set_viewport({.x = 0, .y = 0, .width = 64, .height = 32});
    s.set_scissor({.enabled = 1, .x = 8, .y = 8, .width = 8, .height = 8});
    s.draw_indexed({.index_count = 6, .instance_count = 2});
    s.end_pass({});
    EXPECT_EQ(v.run(s), codes{});
    EXPECT_EQ(v.inner->counters().draws, 1u);
    EXPECT_EQ(v.b->counters().errors, 0u);
}

TEST(validating_backend, pass_state_mistakes_have_their_codes_and_the_frame_ends_balanced) {
    validated v;
    command_stream s;
    s.end_pass({});
    s.begin_pass({});
    s.begin_pass({});
    s.debug_group_begin({});
    EXPECT_EQ(v.run(s), (codes{log_code::validate_end_pass_outside_pass, log_code::validate_pass_inside_pass,
                               log_code::validate_stream_ends_inside_pass}));
    command_stream g;
    g.debug_group_end({});
    g.debug_group_begin({});
    EXPECT_EQ(v.run(g), (codes{log_code::validate_debug_group_unbalanced, log_code::validate_debug_group_unbalanced}));
}

TEST(validating_backend, commands_outside_a_pass_or_inside_a_range_are_refused) {
    validated v;
    command_stream s;
    s.bind_pipeline({.pipeline = v.pipeline});
    s.draw_indexed({.index_count = 3, .instance_count = 1});
    s.begin_pass({});
    s.begin_range({});
    s.update_buffer({.buffer = v.dynamic, .data = s.add_data(std::vector<std::byte>(4))});
    s.end_pass({});
    EXPECT_EQ(v.run(s), (codes{log_code::validate_command_outside_pass, log_code::validate_command_outside_pass,
                               log_code::validate_command_inside_range}));
}

// Every command of command_list.inc, placed where its scope column forbids it, gets that scope's
// code before any check of its fields (a default-filled command is enough).
TEST(validating_backend, every_command_is_refused_outside_its_scope) {
    validated v;
    int placed = 0;
    auto misplace = [&]<class C>(const C& c) {
        command_stream s;
        log_code expected{};
        switch (C::scope) {
            case command_scope::in_pass:
                s.push(c);
                expected = log_code::validate_command_outside_pass;
                break;
            case command_scope::between_passes:
                s.begin_pass({});
                s.push(c);
                s.end_pass({});
                expected = log_code::validate_command_inside_pass;
                break;
            case command_scope::outside_ranges:
                s.begin_pass({});
                s.begin_range({});
                s.push(c);
                s.end_pass({});
                expected = log_code::validate_command_inside_range;
                break;
            default: return;  // the pass brackets have their test above; `anywhere` is refused nowhere
        }
        EXPECT_EQ(v.run(s), codes{expected}) << to_string(C::type);
        ++placed;
    };
#define PACE_MISPLACE(name, scope) misplace(name##_cmd{});
    PACE_COMMAND_LIST(PACE_MISPLACE)
#undef PACE_MISPLACE
    EXPECT_EQ(placed, 22);
}

TEST(validating_backend, viewports_and_scissors_lie_inside_the_target) {
    validated v;
    command_stream s;
    s.begin_pass({});
    s.set_viewport({.x = -1, .y = 0, .width = 64, .height = 32});
    s.set_viewport({.x = 0, .y = 0, .width = 65, .height = 32});
    s.set_viewport({.x = 0, .y = 0, .width = 0, .height = 32});
    s.set_scissor({.enabled = 1, .x = 0, .y = 0, .width = -5, .height = 2});
    s.set_scissor({.enabled = 0, .x = -100});  // disabled: its rectangle is not used
    s.end_pass({});
    EXPECT_EQ(v.run(s), (codes{log_code::validate_viewport, log_code::validate_viewport, log_code::validate_viewport,
                               log_code::validate_scissor}));
}

TEST(validating_backend, a_resize_moves_the_bounds_of_the_default_and_scaled_targets) {
    test::log_capture logs;
    auto b = make_validating_backend(make_null_backend({.width = 64, .height = 32}),
                                     {.default_width = 64, .default_height = 32, .max_texture_size = 256});
    const render_target_handle half = *b->create_render_target({.name = "half", .scale = 0.5f});
    command_stream part;
    part.begin_pass({});
    part.end_pass({});
    ASSERT_TRUE(b->execute_part(part).ok());
    const status inside = b->resize(100, 50);
    ASSERT_FALSE(inside.ok());
    EXPECT_EQ(inside.err().code, log_code::validate_resize_in_frame);
    ASSERT_TRUE(b->execute(command_stream{}).ok());
    ASSERT_TRUE(b->resize(100, 50).ok());
    EXPECT_EQ(b->default_target_size(), (extent2d{100, 50}));

    command_stream s;
    s.begin_pass({});
    s.set_viewport({.x = 0, .y = 0, .width = 100, .height = 50});  // the new default size: inside
    s.end_pass({});
    s.begin_pass({.target = half});
    s.set_viewport({.x = 0, .y = 0, .width = 50, .height = 25});
    s.set_viewport({.x = 0, .y = 0, .width = 51, .height = 25});  // past the half target's new width
    s.end_pass({});
    logs.entries.clear();
    (void)b->execute(s);
    ASSERT_EQ(logs.entries.size(), 1u);
    EXPECT_EQ(logs.entries[0].code, log_code::validate_viewport);
    EXPECT_NE(logs.entries[0].message.find("50x25"), std::string::npos) << logs.entries[0].message;

    // A scaled target that a resize would push past the size limit refuses the resize.
    ASSERT_TRUE(b->create_render_target({.name = "quad", .scale = 2.0f}).ok());
    const status big = b->resize(129, 50);
    ASSERT_FALSE(big.ok());
    EXPECT_NE(big.err().message.find("258x100"), std::string::npos) << big.err().message;
    EXPECT_EQ(b->default_target_size(), (extent2d{100, 50}));
}

TEST(validating_backend, binds_check_streams_offsets_and_formats) {
    validated v;
    command_stream s;
    s.begin_pass({});
    s.bind_vertex_buffer({.stream = 9, .buffer = v.vertices});
    s.bind_vertex_buffer({.buffer = v.vertices, .offset = 97});
    s.bind_index_buffer({.buffer = v.indices, .format = 7});
    s.bind_index_buffer({.buffer = v.indices, .offset = 2, .format = std::uint32_t(index_type::u32)});
    s.set_pass_constants({.data = s.add_data(std::vector<std::byte>(3))});
    s.end_pass({});
    EXPECT_EQ(v.run(s), (codes{log_code::validate_vertex_stream, log_code::validate_buffer_offset,
                               log_code::validate_index_format, log_code::validate_buffer_offset,
                               log_code::validate_pass_constants_size}));
}

TEST(validating_backend, draws_need_their_binds_and_stay_inside_their_buffers) {
    validated v;
    command_stream s;
    s.begin_pass({});
    s.draw_indexed({.index_count = 3, .instance_count = 1});
    s.bind_pipeline({.pipeline = v.pipeline});
    s.draw_indexed({.index_count = 3, .instance_count = 1});
    s.bind_index_buffer({.buffer = v.indices, .format = std::uint32_t(index_type::u32)});
    s.bind_instances({.buffer = v.instances});
    s.draw_indexed({.index_count = 6, .first_index = 1, .instance_count = 1});  // index 7 of 6
    s.draw_indexed({.index_count = 6, .instance_count = 3});                    // 3 of 2 instances
    s.draw_indexed({.index_count = 6, .instance_count = 4000000000u});          // the draw that hung a backend
    s.draw_indexed({.index_count = 6, .instance_count = 2});                    // fine
    s.end_pass({});
    EXPECT_EQ(v.run(s), (codes{log_code::validate_draw_without_pipeline, log_code::validate_draw_without_index_buffer,
                               log_code::validate_draw_index_range, log_code::validate_draw_instance_range,
                               log_code::validate_draw_instance_range}));
    EXPECT_EQ(v.inner->counters().draws, 1u);  // only the valid draw reached the backend
}

TEST(validating_backend, updates_inside_a_pass_only_for_per_frame_buffers) {
    validated v;
    command_stream s;
    s.begin_pass({});
    s.update_buffer({.buffer = v.dynamic, .data = s.add_data(std::vector<std::byte>(64))});
    s.update_buffer({.buffer = v.vertices, .data = s.add_data(std::vector<std::byte>(4))});
    s.update_buffer({.buffer = v.dynamic, .offset = 8, .data = s.add_data(std::vector<std::byte>(64))});
    s.end_pass({});
    EXPECT_EQ(v.run(s), (codes{log_code::validate_update_inside_pass, log_code::out_of_range}));
}

TEST(validating_backend, stale_handles_are_named_in_calls_and_streams) {
    validated v;
    ASSERT_TRUE(v.b->destroy(v.pipeline).ok());
    EXPECT_EQ(v.b->destroy(v.pipeline).err().code, log_code::stale_handle);
    EXPECT_EQ(v.b->destroy(pipeline_handle{40, 1}).err().code, log_code::invalid_handle);
    command_stream s;
    s.begin_pass({});
    s.bind_pipeline({.pipeline = v.pipeline});
    s.end_pass({});
    EXPECT_EQ(v.run(s), (codes{log_code::stale_handle}));
    const status st = v.b->execute(s);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.err().message.find("bind_pipeline: stale pipeline handle"), std::string::npos) << st.err().message;
}

TEST(validating_backend, resource_calls_are_checked_against_the_limits) {
    validated v;
    EXPECT_EQ(v.b->create_texture({.name = "huge", .width = 20000, .height = 4}).err().code, log_code::validate_texture_size);
    const std::byte few[8]{};
    EXPECT_EQ(v.b->create_texture({.name = "short", .width = 4, .height = 4, .pixels = few}).err().code,
              log_code::validate_texture_data);
    EXPECT_EQ(v.b->create_render_target({.name = "wide", .width = 40000, .height = 8}).err().code,
              log_code::validate_target_size);
    const render_target_handle t = *v.b->create_render_target({.name = "t", .width = 8, .height = 8});
    const texture_handle color = *v.b->target_texture(t);
    EXPECT_EQ(v.b->destroy(color).err().code, log_code::validate_target_texture_owned);
    ASSERT_TRUE(v.b->destroy(t).ok());
    EXPECT_EQ(v.b->destroy(color).err().code, log_code::stale_handle);
    EXPECT_EQ(v.b->update_buffer(v.vertices, 90, few).err().code, log_code::out_of_range);
    const render_target_handle shadow = *v.b->create_render_target({.name = "shadow", .width = 8, .height = 8, .has_color = false});
    EXPECT_EQ(v.b->target_texture(shadow).err().code, log_code::validate_target_attachment);
    EXPECT_TRUE(v.b->target_depth_texture(shadow).ok());
}

TEST(validating_backend, only_mapped_buffers_map_and_their_writes_land_in_place) {
    validated v;
    auto m = v.b->map_buffer(v.dynamic);
    ASSERT_FALSE(m.ok());
    EXPECT_NE(m.err().message.find("ring"), std::string::npos);  // names the buffer
    EXPECT_NE(m.err().message.find("dynamic_discardable"), std::string::npos);
    const buffer_handle mapped = *v.b->create_buffer({.name = "mapped", .kind = buffer_kind::instance,
                                                      .usage = buffer_usage::mapped, .size = 128});
    auto bytes = v.b->map_buffer(mapped);
    ASSERT_TRUE(bytes.ok());
    ASSERT_EQ(bytes->size(), 128u);
    const std::byte b7{7};
    ASSERT_TRUE(v.b->update_buffer(mapped, 64, std::span(&b7, 1)).ok());
    EXPECT_EQ((*bytes)[64], b7);  // the same memory
    ASSERT_TRUE(v.b->destroy(mapped).ok());
    EXPECT_FALSE(v.b->map_buffer(mapped).ok());  // stale
    EXPECT_TRUE(v.logs.saw(log_code::stale_handle));
}


// --- GPU work: compute, storage, indirect draws, barriers -----------------------------------

struct validated_gpu : validated {
    buffer_handle storage, small;
    pipeline_handle compute;
    validated_gpu() {
        storage = *b->create_buffer({.name = "storage", .kind = buffer_kind::storage, .size = 1024});
        small = *b->create_buffer({.name = "small", .kind = buffer_kind::storage, .size = 16});
        compute = *b->create_compute_pipeline({.name = "cull", .program = "app.cull"});
    }
};

TEST(validating_backend, valid_compute_work_and_indirect_draws_pass_untouched) {
    validated_gpu v;
    command_stream s;
    s.fill_buffer({.buffer = v.storage, .value = 0});
    s.barrier({.before = access::transfer, .after = access::compute_write});
    s.set_pass_constants({.data = s.add_data(std::vector<std::byte>(sizeof(pass_constants)))});
    s.bind_compute_pipeline({.pipeline = v.compute});
    s.bind_storage({.slot = 0, .buffer = v.storage});
    s.bind_storage({.slot = 7, .buffer = v.storage, .offset = 256, .size = 512});
    s.dispatch({.x = 4, .y = 1, .z = 1});
    s.dispatch_indirect({.buffer = v.storage, .offset = 1012});
    s.barrier({.before = access::compute_write, .after = access::indirect | access::graphics_read});
    v.open(s);
    s.bind_storage({.slot = 0, .buffer = v.storage});
    s.draw_indexed_indirect({.buffer = v.storage, .offset = 0, .draw_count = 51});  // 51 x 20 = 1020 bytes
    s.draw_indexed_indirect({.buffer = v.storage, .offset = 0, .draw_count = 2, .stride = 32});
    s.draw_indexed_indirect_count({.buffer = v.storage, .count_buffer = v.small, .count_offset = 12, .max_draws = 51});
    s.end_pass({});
    EXPECT_EQ(v.run(s), codes{});
    EXPECT_EQ(v.b->counters().errors, 0u);
}

TEST(validating_backend, compute_work_goes_between_passes_with_a_compute_pipeline) {
    validated_gpu v;
    command_stream s;
    s.dispatch({.x = 1, .y = 1, .z = 1});                 // nothing bound
    s.bind_compute_pipeline({.pipeline = v.pipeline});   // a graphics pipeline
    s.bind_compute_pipeline({.pipeline = v.compute});
    s.dispatch({.x = 65536, .y = 1, .z = 1});            // past the limit
    s.begin_pass({});
    s.bind_pipeline({.pipeline = v.compute});            // a compute pipeline drawn with
    s.dispatch({.x = 1, .y = 1, .z = 1});                // inside a pass
    s.barrier({.before = access::compute_write, .after = access::indirect});
    s.fill_buffer({.buffer = v.storage});
    s.end_pass({});
    s.dispatch({.x = 1, .y = 1, .z = 1});                // the pass ended the compute scope's bindings
    EXPECT_EQ(v.run(s), (codes{log_code::validate_dispatch, log_code::validate_pipeline_kind, log_code::validate_dispatch,
                               log_code::validate_pipeline_kind, log_code::validate_command_inside_pass,
                               log_code::validate_command_inside_pass, log_code::validate_command_inside_pass,
                               log_code::validate_dispatch}));
}

TEST(validating_backend, storage_bindings_take_storage_buffers_at_aligned_offsets_in_range) {
    validated_gpu v;
    command_stream s;
    s.bind_storage({.slot = 8, .buffer = v.storage});
    s.bind_storage({.slot = 0, .buffer = v.vertices});
    s.bind_storage({.slot = 0, .buffer = v.storage, .offset = 16});
    s.bind_storage({.slot = 0, .buffer = v.storage, .offset = 768, .size = 512});
    s.bind_storage({.slot = 0, .buffer = v.storage, .offset = 1024});
    EXPECT_EQ(v.run(s), (codes{log_code::validate_storage_binding, log_code::validate_buffer_kind,
                               log_code::validate_storage_binding, log_code::validate_storage_binding,
                               log_code::validate_storage_binding}));
}

TEST(validating_backend, indirect_records_lie_inside_their_buffers) {
    validated_gpu v;
    command_stream s;
    v.open(s);
    s.draw_indexed_indirect({.buffer = v.storage, .draw_count = 52});                   // 1040 bytes of 1024
    s.draw_indexed_indirect({.buffer = v.storage, .offset = 2, .draw_count = 1});       // unaligned
    s.draw_indexed_indirect({.buffer = v.storage, .draw_count = 2, .stride = 12});      // stride under a record
    s.draw_indexed_indirect({.buffer = v.instances, .draw_count = 1});                  // not a storage buffer
    s.draw_indexed_indirect_count({.buffer = v.storage, .count_buffer = v.small, .count_offset = 16, .max_draws = 1});
    s.end_pass({});
    s.dispatch_indirect({.buffer = v.small, .offset = 8});
    EXPECT_EQ(v.run(s), (codes{log_code::validate_indirect_range, log_code::validate_buffer_offset,
                               log_code::validate_indirect_range, log_code::validate_buffer_kind,
                               log_code::validate_indirect_range, log_code::validate_dispatch}));
}

TEST(validating_backend, barriers_name_accesses_and_fills_cover_whole_words) {
    validated_gpu v;
    command_stream s;
    s.barrier({.before = 0, .after = access::indirect});
    s.barrier({.before = access::compute_write, .after = 1u << 9});
    s.fill_buffer({.buffer = v.storage, .offset = 0, .size = 6});
    s.fill_buffer({.buffer = v.storage, .offset = 1020, .size = 8});
    s.fill_buffer({.buffer = v.vertices});
    EXPECT_EQ(v.run(s), (codes{log_code::validate_barrier, log_code::validate_barrier, log_code::validate_buffer_offset,
                               log_code::validate_indirect_range, log_code::validate_buffer_kind}));
}

TEST(validating_backend, copies_are_whole_words_inside_both_buffers_and_never_into_a_ring) {
    validated_gpu v;
    command_stream s;
    s.copy_buffer({.source = v.storage, .destination = v.small, .destination_offset = 8, .size = 8});  // fits
    s.copy_buffer({.source = v.storage, .destination = v.small, .destination_offset = 12, .size = 8}); // past small's 16
    s.copy_buffer({.source = v.storage, .destination = v.small, .size = 6});                          // not whole words
    s.copy_buffer({.source = v.storage, .destination = v.dynamic, .size = 4});                        // into a ring
    s.copy_buffer({.source = v.storage, .source_offset = 0, .destination = v.storage, .destination_offset = 4, .size = 8});
    s.begin_pass({});
    s.copy_buffer({.source = v.storage, .destination = v.small, .size = 4});
    s.end_pass({});
    EXPECT_EQ(v.run(s), (codes{log_code::validate_indirect_range, log_code::validate_buffer_offset,
                               log_code::validate_buffer_kind, log_code::validate_buffer_offset,
                               log_code::validate_command_inside_pass}));
}

TEST(validating_backend, depth_is_copied_from_single_sampled_depth32f_into_room_for_it) {
    validated_gpu v;
    const buffer_handle frame = *v.b->create_buffer({.name = "frame", .kind = buffer_kind::storage, .size = 64 * 32 * 4});
    const render_target_handle small = *v.b->create_render_target({.name = "small", .width = 4, .height = 4});
    const render_target_handle stencil =
        *v.b->create_render_target({.name = "stencil", .width = 2, .height = 2, .depth_format = texture_format::depth24_stencil8});
    const render_target_handle samples = *v.b->create_render_target({.name = "samples", .width = 2, .height = 2, .samples = 4});
    const render_target_handle flat = *v.b->create_render_target({.name = "flat", .width = 2, .height = 2, .has_depth = false});
    command_stream s;
    s.copy_depth({.target = {}, .buffer = frame});          // the default target, 64x32: fits
    s.copy_depth({.target = small, .buffer = v.storage, .offset = 960});  // 64 bytes from 960: fits
    s.copy_depth({.target = {}, .buffer = v.storage});      // 8 KiB into 1 KiB
    s.copy_depth({.target = small, .buffer = v.vertices});  // not a storage buffer
    s.copy_depth({.target = stencil, .buffer = v.storage});
    s.copy_depth({.target = samples, .buffer = v.storage});
    s.copy_depth({.target = flat, .buffer = v.storage});
    s.begin_pass({});
    s.copy_depth({.target = small, .buffer = v.storage});
    s.end_pass({});
    EXPECT_EQ(v.run(s), (codes{log_code::validate_indirect_range, log_code::validate_buffer_kind,
                               log_code::validate_target_attachment, log_code::validate_target_attachment,
                               log_code::validate_target_attachment, log_code::validate_command_inside_pass}));
}

TEST(validating_backend, buffers_are_read_back_in_range_between_frames) {
    validated_gpu v;
    const buffer_handle mapped =
        *v.b->create_buffer({.name = "mapped", .kind = buffer_kind::storage, .usage = buffer_usage::mapped, .size = 64});
    std::span<std::byte> bytes = *v.b->map_buffer(mapped);
    for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = std::byte(i);
    auto read = v.b->read_buffer(mapped, 8, 4);
    ASSERT_TRUE(read.ok()) << read.err().message;
    EXPECT_EQ(*read, (std::vector<std::byte>{std::byte(8), std::byte(9), std::byte(10), std::byte(11)}));
    EXPECT_EQ(v.b->read_buffer(mapped, 0, 0)->size(), 64u);
    auto past = v.b->read_buffer(mapped, 60, 8);
    ASSERT_FALSE(past.ok());
    EXPECT_EQ(past.err().code, log_code::validate_buffer_offset);
    command_stream part;
    part.fill_buffer({.buffer = v.storage});
    ASSERT_TRUE(v.b->execute_part(part).ok());
    auto in_frame = v.b->read_buffer(mapped, 0, 4);
    ASSERT_FALSE(in_frame.ok());
    EXPECT_EQ(in_frame.err().code, log_code::validate_read_in_frame);
    (void)v.b->execute(command_stream{});
    // The null device runs no GPU work: a buffer it does not hold in memory has nothing to read.
    auto unheld = v.b->read_buffer(v.storage, 0, 4);
    ASSERT_FALSE(unheld.ok());
    EXPECT_EQ(unheld.err().code, log_code::unsupported);
    v.logs.entries.clear();
}

TEST(validating_backend, a_storage_buffer_is_not_a_ring) {
    validated_gpu v;
    auto ring = v.b->create_buffer(
        {.name = "ring_storage", .kind = buffer_kind::storage, .usage = buffer_usage::dynamic_discardable, .size = 64});
    ASSERT_FALSE(ring.ok());
    EXPECT_NE(ring.err().message.find("'ring_storage': a storage buffer is not dynamic_discardable"), std::string::npos)
        << ring.err().message;
    v.logs.entries.clear();
}


TEST(validating_backend, updates_go_between_passes_and_fit_what_they_rewrite) {
    validated v;
    const std::byte sixteen[16]{};
    const parameter_block_handle block =
        *v.b->create_parameter_block({.name = "block", .constants = std::vector<std::byte>(16)});
    const texture_handle texture = *v.b->create_texture({.name = "tex", .width = 4, .height = 2});
    const texture_handle mipmapped = *v.b->create_texture({.name = "mipped", .width = 4, .height = 4, .generate_mipmaps = true});
    const render_target_handle target = *v.b->create_render_target({.name = "rt", .width = 8, .height = 8});
    const texture_handle drawn = *v.b->target_texture(target);
    command_stream s;
    s.update_parameters({.parameters = block, .data = s.add_data(sixteen)});                                    // fits
    s.update_parameters({.parameters = block, .data = s.add_data(std::vector<std::byte>(20))});               // past its 16
    s.update_texture({.texture = texture, .x = 2, .y = 1, .width = 2, .height = 1, .data = s.add_data(std::vector<std::byte>(8))});
    s.update_texture({.texture = texture, .x = 3, .y = 0, .width = 2, .height = 1, .data = s.add_data(std::vector<std::byte>(8))});
    s.update_texture({.texture = texture, .width = 1, .height = 1, .data = s.add_data(std::vector<std::byte>(3))});
    s.update_texture({.texture = mipmapped, .width = 1, .height = 1, .data = s.add_data(std::vector<std::byte>(4))});
    s.update_texture({.texture = drawn, .width = 1, .height = 1, .data = s.add_data(std::vector<std::byte>(4))});
    s.begin_pass({});
    s.update_parameters({.parameters = block, .data = s.add_data(sixteen)});
    s.end_pass({});
    EXPECT_EQ(v.run(s), (codes{log_code::validate_parameters_mismatch, log_code::validate_texture_size,
                               log_code::validate_texture_data, log_code::validate_texture_data,
                               log_code::validate_target_texture_owned, log_code::validate_command_inside_pass}));
}

TEST(validating_backend, depth24_stencil8_is_a_target_depth_format_only) {
    validated v;
    auto t = v.b->create_texture({.name = "d24", .width = 4, .height = 4, .format = texture_format::depth24_stencil8});
    ASSERT_FALSE(t.ok());
    EXPECT_EQ(t.err().code, log_code::validate_texture_data);
    EXPECT_NE(t.err().message.find("depth24_stencil8 is a render target's depth format"), std::string::npos);
    EXPECT_TRUE(v.b->create_render_target({.name = "rt", .width = 4, .height = 4, .depth_format = texture_format::depth24_stencil8}).ok());
    v.logs.entries.clear();
}

}  // namespace
}  // namespace pace
