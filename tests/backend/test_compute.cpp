// GPU work on every backend: compute programs over storage buffers, read back and checked
// against the same computation on the CPU; dispatches and draws whose arguments a compute pass
// wrote; barriers between them; and indirect draws that draw exactly what direct ones do.
#include <cstring>
#include <numeric>

#include "backend_fixture.hpp"
#include "pace/stream/barrier.hpp"

namespace pace::test {
namespace {

template <class T>
std::vector<T> as(const std::vector<std::byte>& bytes) {
    std::vector<T> out(bytes.size() / sizeof(T));
    std::memcpy(out.data(), bytes.data(), out.size() * sizeof(T));
    return out;
}

// out[i] = in[i] * in[i].
const char* square = R"(#version 450
#include "pace.glsl"
layout(local_size_x = 64) in;
PACE_STORAGE(0) readonly buffer input_values { float values[]; } in_;
PACE_STORAGE(1) writeonly buffer output_values { float squares[]; } out_;
void main() {
    const uint i = gl_GlobalInvocationID.x;
    out_.squares[i] = in_.values[i] * in_.values[i];
}
)";

// Order-preserving compaction in three dispatches, as GPU culling does it: each workgroup
// counts its kept items, one workgroup scans the counts, and each workgroup scatters its kept
// items' indices after those of the workgroups before it, in order within itself.
const char* compact_count = R"(#version 450
#include "pace.glsl"
layout(local_size_x = 64) in;
PACE_STORAGE(0) readonly buffer items { uint keys[]; } items_;
PACE_STORAGE(1) buffer groups { uint counts[]; } groups_;
shared uint kept;
void main() {
    if (gl_LocalInvocationIndex == 0) kept = 0;
    barrier();
    if (items_.keys[gl_GlobalInvocationID.x] % 3u != 0u) atomicAdd(kept, 1u);
    barrier();
    if (gl_LocalInvocationIndex == 0) groups_.counts[gl_WorkGroupID.x] = kept;
}
)";
const char* compact_scan = R"(#version 450
#include "pace.glsl"
layout(local_size_x = 1) in;
PACE_STORAGE(1) buffer groups { uint counts[]; } groups_;
PACE_STORAGE(3) buffer total { uint kept; } total_;
void main() {
    uint sum = 0u;
    for (uint g = 0u; g < groups_.counts.length(); ++g) {
        const uint n = groups_.counts[g];
        groups_.counts[g] = sum;
        sum += n;
    }
    total_.kept = sum;
}
)";
const char* compact_scatter = R"(#version 450
#include "pace.glsl"
layout(local_size_x = 64) in;
PACE_STORAGE(0) readonly buffer items { uint keys[]; } items_;
PACE_STORAGE(1) readonly buffer groups { uint first[]; } groups_;
PACE_STORAGE(2) writeonly buffer kept { uint indices[]; } kept_;
shared uint flags[64];
void main() {
    const uint i = gl_GlobalInvocationID.x, l = gl_LocalInvocationIndex;
    const uint keep = items_.keys[i] % 3u != 0u ? 1u : 0u;
    flags[l] = keep;
    barrier();
    uint before = 0u;
    for (uint k = 0u; k < l; ++k) before += flags[k];
    if (keep == 1u) kept_.indices[groups_.first[gl_WorkGroupID.x] + before] = i;
}
)";

// Writes the dispatch arguments (x, 1, 1) and, for the draws, two records and a count.
const char* write_arguments = R"(#version 450
#include "pace.glsl"
layout(local_size_x = 1) in;
struct draw_record { uint index_count, instance_count, first_index; int base_vertex; uint first_instance; };
PACE_STORAGE(0) writeonly buffer dispatch_args { uint x, y, z; } dispatch_;
PACE_STORAGE(1) writeonly buffer draw_args { draw_record draws[2]; } draws_;
PACE_STORAGE(2) writeonly buffer draw_count { uint count; } count_;
void main() {
    dispatch_.x = 5u; dispatch_.y = 1u; dispatch_.z = 1u;
    draws_.draws[0] = draw_record(6u, 1u, 0u, 0, 0u);
    draws_.draws[1] = draw_record(6u, 1u, 0u, 4, 0u);
    count_.count = 1u;
}
)";
// Counts its invocations.
const char* count_invocations = R"(#version 450
#include "pace.glsl"
layout(local_size_x = 32) in;
PACE_STORAGE(0) buffer counter { uint invocations; } counter_;
void main() { atomicAdd(counter_.invocations, 1u); }
)";

class compute_test : public backend_test {
protected:
    pipeline_handle compute(const std::string& name, const char* source) {
        const status made = b->create_program({.name = name, .compute_source = source});
        EXPECT_TRUE(made.ok()) << (made ? "" : made.err().message);
        auto p = b->create_compute_pipeline({.name = name, .program = name});
        EXPECT_TRUE(p.ok()) << (p ? "" : p.err().message);
        return p ? *p : pipeline_handle{};
    }
    buffer_handle storage(const std::string& name, std::span<const std::byte> data, std::size_t size = 0) {
        auto h = b->create_buffer({.name = name, .kind = buffer_kind::storage, .usage = buffer_usage::static_,
                                   .size = size ? size : data.size(), .initial_data = data});
        EXPECT_TRUE(h.ok()) << (h ? "" : h.err().message);
        return h ? *h : buffer_handle{};
    }
    // Squares `in` (n floats) into a new buffer after whatever `s` holds already; what it wrote.
    std::vector<float> squares_of(command_stream& s, buffer_handle in, std::uint32_t n) {
        const buffer_handle out = storage("squares", {}, n * 4);
        s.bind_compute_pipeline({.pipeline = compute("app.square", square)});
        s.bind_storage({.slot = 0, .buffer = in});
        s.bind_storage({.slot = 1, .buffer = out});
        s.dispatch({.x = n / 64, .y = 1, .z = 1});
        s.barrier({.before = access::compute_write, .after = access::transfer});
        EXPECT_TRUE(b->execute(s).ok());
        return as<float>(read(out));
    }
    std::vector<std::byte> read(buffer_handle h) {
        auto bytes = b->read_buffer(h, 0, 0);
        EXPECT_TRUE(bytes.ok()) << (bytes ? "" : bytes.err().message);
        return bytes ? *bytes : std::vector<std::byte>{};
    }
    // Two quads side by side in one vertex buffer: the left at base vertex 0, the right at 4.
    buffer_handle two_quads() {
        const quad_vertex v[8] = {{{-0.8f, -0.5f, -1}, {0, 0}}, {{-0.1f, -0.5f, -1}, {1, 0}}, {{-0.1f, 0.5f, -1}, {1, 1}},
                                  {{-0.8f, 0.5f, -1}, {0, 1}},  {{0.1f, -0.5f, -1}, {0, 0}},  {{0.8f, -0.5f, -1}, {1, 0}},
                                  {{0.8f, 0.5f, -1}, {1, 1}},   {{0.1f, 0.5f, -1}, {0, 1}}};
        auto h = b->create_buffer({.name = "two_quads", .initial_data = std::as_bytes(std::span(v))});
        EXPECT_TRUE(h.ok());
        return h ? *h : buffer_handle{};
    }
    // A pass with the two quads' mesh bound, drawn by `draws`.
    template <class F>
    image_rgba8 draw_quads(command_stream& s, F&& draws) {
        const pipeline_handle p = pipeline("flat_color", false);
        const parameter_block_handle red = color({1, 0, 0, 1});
        const buffer_handle quads = two_quads();
        begin(s, {}, {0, 0, 0, 1});
        s.bind_pipeline({.pipeline = p});
        s.bind_parameters({.parameters = red});
        s.bind_vertex_buffer({.stream = 0, .buffer = quads});
        s.bind_index_buffer({.buffer = kit->quad_indices(), .format = std::uint32_t(index_type::u32)});
        s.bind_instances({.buffer = kit->identity_instance()});
        draws(s);
        s.end_pass({});
        return run(s);
    }
};

TEST_P(compute_test, a_compute_program_writes_what_the_cpu_computes) {
    std::vector<float> values(1024);
    std::iota(values.begin(), values.end(), 0.0f);
    const buffer_handle in = storage("values", std::as_bytes(std::span(values)));
    command_stream s;
    const std::vector<float> squares = squares_of(s, in, 1024);
    ASSERT_EQ(squares.size(), values.size());
    for (std::size_t i = 0; i < values.size(); ++i) ASSERT_EQ(squares[i], values[i] * values[i]) << "at " << i;
}

// An update_buffer in the stream is ordered before the compute work after it, as it is before
// draws (Vulkan's synchronization validation would name a missing barrier).
TEST_P(compute_test, a_buffer_updated_in_the_stream_is_what_the_next_dispatch_reads) {
    std::vector<float> values(256, 3.0f);
    const buffer_handle in = storage("values", std::as_bytes(std::span(values)));
    std::vector<float> fresh(256);
    std::iota(fresh.begin(), fresh.end(), -128.0f);
    command_stream s;
    s.update_buffer({.buffer = in, .data = s.add_data(std::as_bytes(std::span(fresh)))});
    const std::vector<float> squares = squares_of(s, in, 256);
    ASSERT_EQ(squares.size(), fresh.size());
    for (std::size_t i = 0; i < fresh.size(); ++i) ASSERT_EQ(squares[i], fresh[i] * fresh[i]) << "at " << i;
}

TEST_P(compute_test, order_preserving_compaction_keeps_the_cpu_order) {
    constexpr std::uint32_t n = 64 * 40;
    std::vector<std::uint32_t> keys(n);
    std::uint32_t x = 12345;
    for (std::uint32_t& k : keys) k = (x = x * 1664525u + 1013904223u) >> 8;
    std::vector<std::uint32_t> expected;
    for (std::uint32_t i = 0; i < n; ++i)
        if (keys[i] % 3 != 0) expected.push_back(i);
    const buffer_handle items = storage("keys", std::as_bytes(std::span(keys)));
    const buffer_handle groups = storage("group_counts", {}, n / 64 * 4);
    const buffer_handle kept = storage("kept", {}, n * 4);
    const buffer_handle total = storage("total", {}, 4);
    command_stream s;
    s.fill_buffer({.buffer = kept, .value = 0xffffffffu});
    s.barrier({.before = access::transfer, .after = access::compute_write});
    s.bind_compute_pipeline({.pipeline = compute("app.compact_count", compact_count)});
    s.bind_storage({.slot = 0, .buffer = items});
    s.bind_storage({.slot = 1, .buffer = groups});
    s.bind_storage({.slot = 2, .buffer = kept});
    s.bind_storage({.slot = 3, .buffer = total});
    s.dispatch({.x = n / 64, .y = 1, .z = 1});
    s.barrier({.before = access::compute_write, .after = access::compute_read | access::compute_write});
    s.bind_compute_pipeline({.pipeline = compute("app.compact_scan", compact_scan)});
    s.dispatch({.x = 1, .y = 1, .z = 1});
    s.barrier({.before = access::compute_write, .after = access::compute_read | access::compute_write});
    s.bind_compute_pipeline({.pipeline = compute("app.compact_scatter", compact_scatter)});
    s.dispatch({.x = n / 64, .y = 1, .z = 1});
    s.barrier({.before = access::compute_write, .after = access::transfer});
    ASSERT_TRUE(b->execute(s).ok());
    const std::vector<std::uint32_t> out = as<std::uint32_t>(read(kept));
    ASSERT_EQ(as<std::uint32_t>(read(total)), std::vector<std::uint32_t>{std::uint32_t(expected.size())});
    ASSERT_EQ(std::vector<std::uint32_t>(out.begin(), out.begin() + expected.size()), expected);
    for (std::size_t i = expected.size(); i < out.size(); ++i) ASSERT_EQ(out[i], 0xffffffffu) << "written past the kept count";
}

TEST_P(compute_test, dispatch_indirect_runs_the_groups_a_compute_pass_wrote) {
    const buffer_handle dispatch_args = storage("dispatch_args", {}, sizeof(dispatch_arguments));
    const buffer_handle draw_args = storage("draw_args", {}, 2 * sizeof(draw_indexed_arguments));
    const buffer_handle count = storage("draw_count", {}, 4);
    const buffer_handle counter = storage("counter", {}, 4);
    command_stream s;
    s.fill_buffer({.buffer = counter, .value = 0});
    // atomicAdd reads as well as writes.
    s.barrier({.before = access::transfer, .after = access::compute_read | access::compute_write});
    s.bind_compute_pipeline({.pipeline = compute("app.write_arguments", write_arguments)});
    s.bind_storage({.slot = 0, .buffer = dispatch_args});
    s.bind_storage({.slot = 1, .buffer = draw_args});
    s.bind_storage({.slot = 2, .buffer = count});
    s.dispatch({.x = 1, .y = 1, .z = 1});
    s.barrier({.before = access::compute_write, .after = access::indirect});
    s.bind_compute_pipeline({.pipeline = compute("app.count_invocations", count_invocations)});
    s.bind_storage({.slot = 0, .buffer = counter});
    s.dispatch_indirect({.buffer = dispatch_args});
    s.barrier({.before = access::compute_write, .after = access::transfer});
    ASSERT_TRUE(b->execute(s).ok());
    EXPECT_EQ(as<std::uint32_t>(read(counter)), std::vector<std::uint32_t>{5u * 32u});
    EXPECT_EQ(as<std::uint32_t>(read(dispatch_args)), (std::vector<std::uint32_t>{5, 1, 1}));
    EXPECT_EQ(as<std::uint32_t>(read(draw_args)), (std::vector<std::uint32_t>{6, 1, 0, 0, 0, 6, 1, 0, 4, 0}));
}

TEST_P(compute_test, indirect_draws_draw_what_direct_draws_do) {
    command_stream direct;
    const image_rgba8 both = draw_quads(direct, [](command_stream& s) {
        s.draw_indexed({.index_count = 6, .instance_count = 1});
        s.draw_indexed({.index_count = 6, .base_vertex = 4, .instance_count = 1});
    });
    EXPECT_EQ(both.at(16, 32), (rgba8{255, 0, 0, 255}));
    EXPECT_EQ(both.at(48, 32), (rgba8{255, 0, 0, 255}));
    EXPECT_EQ(both.at(32, 32), (rgba8{0, 0, 0, 255}));

    const draw_indexed_arguments records[2] = {{6, 1, 0, 0, 0}, {6, 1, 0, 4, 0}};
    const buffer_handle args = storage("args", std::as_bytes(std::span(records)));
    command_stream indirect;
    EXPECT_EQ(draw_quads(indirect, [&](command_stream& s) { s.draw_indexed_indirect({.buffer = args, .draw_count = 2}); }).pixels,
              both.pixels);

    // The same records with a stride of 32 bytes between them.
    std::vector<std::byte> strided(52);
    std::memcpy(strided.data(), &records[0], 20);
    std::memcpy(strided.data() + 32, &records[1], 20);
    const buffer_handle spaced = storage("spaced", strided);
    command_stream wide;
    EXPECT_EQ(draw_quads(wide, [&](command_stream& s) {
                  s.draw_indexed_indirect({.buffer = spaced, .draw_count = 2, .stride = 32});
              }).pixels,
              both.pixels);
}

TEST_P(compute_test, a_counted_indirect_draw_draws_the_count_a_compute_pass_wrote) {
    command_stream direct;
    const image_rgba8 left = draw_quads(direct, [](command_stream& s) { s.draw_indexed({.index_count = 6, .instance_count = 1}); });
    EXPECT_EQ(left.at(16, 32), (rgba8{255, 0, 0, 255}));
    EXPECT_EQ(left.at(48, 32), (rgba8{0, 0, 0, 255}));

    const buffer_handle dispatch_args = storage("dispatch_args", {}, sizeof(dispatch_arguments));
    const buffer_handle draw_args = storage("draw_args", {}, 2 * sizeof(draw_indexed_arguments));
    const buffer_handle count = storage("draw_count", {}, 4);
    command_stream s;
    s.bind_compute_pipeline({.pipeline = compute("app.write_arguments", write_arguments)});
    s.bind_storage({.slot = 0, .buffer = dispatch_args});
    s.bind_storage({.slot = 1, .buffer = draw_args});
    s.bind_storage({.slot = 2, .buffer = count});
    s.dispatch({.x = 1, .y = 1, .z = 1});
    s.barrier({.before = access::compute_write, .after = access::indirect});
    // Two records, a count of 1 written on the GPU: the left quad alone.
    EXPECT_EQ(draw_quads(s, [&](command_stream& c) {
                  c.draw_indexed_indirect_count({.buffer = draw_args, .count_buffer = count, .max_draws = 2});
              }).pixels,
              left.pixels);
}

TEST_P(compute_test, fill_buffer_sets_the_words_it_names) {
    const std::vector<std::uint32_t> zeros(16, 7u);
    const buffer_handle h = storage("words", std::as_bytes(std::span(zeros)));
    command_stream s;
    s.fill_buffer({.buffer = h, .offset = 8, .size = 16, .value = 0xabcd1234u});
    s.barrier({.before = access::transfer, .after = access::transfer});
    ASSERT_TRUE(b->execute(s).ok());
    std::vector<std::uint32_t> expected(16, 7u);
    for (int i = 2; i < 6; ++i) expected[i] = 0xabcd1234u;
    EXPECT_EQ(as<std::uint32_t>(read(h)), expected);
    auto part = b->read_buffer(h, 8, 8);
    ASSERT_TRUE(part.ok());
    EXPECT_EQ(as<std::uint32_t>(*part), (std::vector<std::uint32_t>{0xabcd1234u, 0xabcd1234u}));
}

// Counters read a few frames late, without waiting: frame F's compute pass counts F + 1
// invocations, copies the count into region F of a mapped buffer (frame_latency() + 1 regions),
// and once frame F + frame_latency() has been executed the CPU reads it there.
TEST_P(compute_test, counters_copied_into_a_mapped_buffer_are_read_frame_latency_frames_later) {
    const pipeline_handle counting = compute("app.count_invocations", count_invocations);
    const buffer_handle counter = storage("counter", {}, 4);
    const std::uint32_t regions = b->frame_latency() + 1;
    auto readback = b->create_buffer(
        {.name = "readback", .kind = buffer_kind::storage, .usage = buffer_usage::mapped, .size = regions * 4});
    ASSERT_TRUE(readback.ok()) << readback.err().message;
    const std::span<std::byte> mapped = *b->map_buffer(*readback);
    constexpr std::uint32_t frames = 8;
    std::vector<std::uint32_t> seen;
    for (std::uint32_t f = 0; f < frames; ++f) {
        command_stream s;
        s.fill_buffer({.buffer = counter, .value = 0});
        s.barrier({.before = access::transfer, .after = access::compute_read | access::compute_write});
        s.bind_compute_pipeline({.pipeline = counting});
        s.bind_storage({.slot = 0, .buffer = counter});
        for (std::uint32_t i = 0; i <= f; ++i) s.dispatch({.x = 1, .y = 1, .z = 1});  // 32 invocations each
        s.barrier({.before = access::compute_write, .after = access::transfer});
        s.copy_buffer({.source = counter, .destination = *readback, .destination_offset = (f % regions) * 4u, .size = 4});
        s.barrier({.before = access::transfer, .after = access::host_read});
        ASSERT_TRUE(b->execute(s).ok());
        // Frame f - latency is done now: its region holds its count.
        if (f >= b->frame_latency()) {
            const std::uint32_t done = f - b->frame_latency();
            std::uint32_t value = 0;
            std::memcpy(&value, mapped.data() + (done % regions) * 4, 4);
            seen.push_back(value);
            EXPECT_EQ(value, (done + 1) * 32u) << "frame " << done << ", read after frame " << f;
        }
    }
    EXPECT_EQ(seen.size(), frames - b->frame_latency());
}

// copy_depth: the depth a pass drew, one float a pixel in memory order (row 0 first, as
// read_pixels), from the default target and from a render target of another size.
TEST_P(compute_test, copy_depth_copies_the_depth_a_pass_drew_in_memory_order) {
    for (const bool own : {false, true}) {
        SCOPED_TRACE(own ? "a render target of 40x24" : "the default target");
        const std::uint32_t w = own ? 40 : size, h = own ? 24 : size;
        const render_target_handle target = own ? kit->target({.name = "depth_source", .width = w, .height = h}) : render_target_handle{};
        const buffer_handle depth = storage("depth", {}, std::size_t(w) * h * 4);
        command_stream s;
        begin(s, target, {0, 0, 0, 1}, w, h);
        // The lower left quarter (clip y from -1: memory row 0 up), at view z -2: depth 0.2.
        draw(s, pipeline("flat_color", false), color({1, 0, 0, 1}), quad(-1.0f, -1.0f, 0.0f, 0.0f, -2.0f));
        s.end_pass({});
        s.copy_depth({.target = target, .buffer = depth, .offset = 0});
        s.barrier({.before = access::transfer, .after = access::transfer});
        const image_rgba8 img = run(s, target);
        const std::vector<float> z = as<float>(read(depth));
        ASSERT_EQ(z.size(), std::size_t(w) * h);
        ASSERT_EQ(img.at(1, 1), (rgba8{255, 0, 0, 255}));  // row 0 is clip y = -1
        std::uint32_t drawn = 0;
        for (std::uint32_t y = 0; y < h; ++y)
            for (std::uint32_t x = 0; x < w; ++x) {
                const float d = z[std::size_t(y) * w + x];
                if (img.at(x, y).r == 255) {
                    ++drawn;
                    ASSERT_NEAR(d, 0.2f, 1e-6f) << "at " << x << ", " << y;
                } else {
                    ASSERT_EQ(d, 1.0f) << "at " << x << ", " << y;  // the clear
                }
            }
        EXPECT_EQ(drawn, w * h / 4);
    }
}

TEST_P(compute_test, compute_and_graphics_programs_are_not_interchangeable) {
    ASSERT_TRUE(b->create_program({.name = "app.square", .compute_source = square}).ok());
    auto drawn = b->create_pipeline({.name = "drawn", .program = "app.square"});
    ASSERT_FALSE(drawn.ok());
    EXPECT_NE(drawn.err().message.find("'app.square' is a compute program"), std::string::npos) << drawn.err().message;
    auto dispatched = b->create_compute_pipeline({.name = "dispatched", .program = "flat_color"});
    ASSERT_FALSE(dispatched.ok());
    EXPECT_NE(dispatched.err().message.find("'flat_color' has no compute stage"), std::string::npos) << dispatched.err().message;
    auto both = b->create_program({.name = "app.both", .vertex_source = "x", .compute_source = square});
    ASSERT_FALSE(both.ok());
    EXPECT_NE(both.err().message.find("a compute program has its compute stage alone"), std::string::npos);
    // A storage block outside set 2.
    auto misplaced = b->create_program({.name = "app.misplaced", .compute_source = R"(#version 450
layout(local_size_x = 1) in;
layout(std430, set = 1, binding = 3) buffer b { uint x; } b_;
void main() { b_.x = 1u; }
)"});
    ASSERT_FALSE(misplaced.ok());
    EXPECT_NE(misplaced.err().message.find("storage block 'b' at set 1, binding 3"), std::string::npos)
        << misplaced.err().message;
    errors.clear();
}

INSTANTIATE_TEST_SUITE_P(backends, compute_test, ::testing::ValuesIn(headless_cases()),
                         [](const auto& info) { return info.param.label(); });

}  // namespace
}  // namespace pace::test
