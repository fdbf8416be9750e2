// Micro-benchmarks of the frame pipeline's CPU stages (Google Benchmark; not run by ctest):
// culling + keying, the three sorts, batching + encoding, and the whole CPU frame, at 10k, 100k
// and 1M jobs or instances, on one thread and on all cores.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>

#include <tbb/parallel_sort.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>

#include "pace/default_pass.hpp"
#include "pace/null_backend.hpp"
#include "pace/radix_sort.hpp"
#include "pace/render_queue.hpp"
#include "pace/instance.hpp"
#include "pace/sort_key.hpp"
#include "pace/scenes/pacemark_scene.hpp"

namespace {

using namespace pace;

std::vector<sort_entry> pacemark_like_keys(std::size_t n) {
    // A pass, six materials and 24-bit depths, as the Pacemark frame produces them.
    std::mt19937_64 rng(7);
    std::vector<sort_entry> v(n);
    for (std::size_t i = 0; i < n; ++i)
        v[i] = {pace::sort_key::encode(0, false, std::uint16_t(rng() % 6), std::uint32_t(rng() & 0xffffff)),
                std::uint32_t(i)};
    return v;
}

void bm_sort(benchmark::State& state, sort_algorithm algorithm) {
    const auto n = std::size_t(state.range(0));
    const std::vector<sort_entry> input = pacemark_like_keys(n);
    std::vector<sort_entry> v(n), scratch(n);
    tbb::task_arena arena(int(state.range(1)));
    auto less = [](const sort_entry& a, const sort_entry& b) { return a.key != b.key ? a.key < b.key : a.seq < b.seq; };
    for (auto _ : state) {
        std::copy(input.begin(), input.end(), v.begin());
        arena.execute([&] {
            switch (algorithm) {
                case sort_algorithm::std_sort: std::sort(v.begin(), v.end(), less); break;
                case sort_algorithm::tbb_sort: tbb::parallel_sort(v.begin(), v.end(), less); break;
                case sort_algorithm::radix: radix_sort(v, scratch); break;
            }
        });
        benchmark::DoNotOptimize(v.data());
    }
    state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(n));
}

void bm_sort_std(benchmark::State& s) { bm_sort(s, sort_algorithm::std_sort); }
void bm_sort_tbb(benchmark::State& s) { bm_sort(s, sort_algorithm::tbb_sort); }
void bm_sort_radix(benchmark::State& s) { bm_sort(s, sort_algorithm::radix); }

// The whole CPU frame on the null backend: cull + key + sort + batch + encode. Items are
// instances in the scene (the camera sees about a tenth of them).
void bm_frame(benchmark::State& state) {
    auto b = make_null_backend();
    auto s = pacemark::scene::create(*b, {.instances = std::uint32_t(state.range(0))});
    s.value()->renderer().set_threads(std::uint32_t(state.range(1)));
    std::uint64_t frame = 0;
    // Warm-up: the first frames size the queues' buffers (page faults), as pacemark's --warmup.
    for (; frame < 3; ++frame) {
        s.value()->set_frame(frame);
        (void)s.value()->renderer().render();
    }
    s.value()->renderer().profiler().reset();
    for (auto _ : state) {
        s.value()->set_frame(frame++);
        benchmark::DoNotOptimize(s.value()->renderer().render());
    }
    state.SetItemsProcessed(std::int64_t(state.iterations()) * state.range(0));
    const auto& prof = s.value()->renderer().profiler();
    for (stage st : {stage::cull, stage::key, stage::sort, stage::encode})
        state.counters[std::string(to_string(st)) + "_ms"] = summarize(prof.samples(st)).median;
}

// The queue's stages alone, on the Pacemark crowd as one submission list: cull + key
// (insert_visible), and batch + encode (encode_instances, encode_draws) of the sorted jobs.
// Items are the jobs the stage handles: instances for culling, visible jobs for encoding.
struct queue_bench {
    std::unique_ptr<backend> b = make_null_backend();
    scene_database db{*b};
    submission_list list;
    render_queue queue;
    profiler prof;
    command_stream stream;
    buffer_handle instances;
    camera cam;

    explicit queue_bench(std::uint32_t n) {
        const mesh_data box = pacemark::make_box();
        const pipeline_handle p = *b->create_pipeline({.name = "flat", .program = "flat_color", .format = interleaved_format(box)});
        std::vector<material_handle> materials;
        for (std::uint32_t face = 0; face < 6; ++face) {
            parameter_block_desc pd{.name = "face"};
            pd.set_constants(pacemark::face_color(face));
            materials.push_back(*db.add_material({.name = "face", .passes = {{p, *b->create_parameter_block(pd)}}}));
        }
        const mesh_handle mesh = *db.add_mesh(box, materials);
        const std::uint32_t side = pacemark::grid_side(n);
        for (std::uint32_t i = 0; i < n; ++i)
            list.submit(db, instance(mesh, glm::translate(glm::mat4(1.0f), pacemark::cell_center(i, side))));
        instances = *b->create_buffer({.name = "instances", .kind = buffer_kind::instance,
                                       .usage = buffer_usage::dynamic_discardable, .size = std::size_t(n) * 6 * 64});
        cam.look_at(glm::vec3(0.0f), pacemark::view_direction(0));
        cam.set_perspective(glm::radians(60.0f), 16.0f / 9.0f, 0.1f, 4.0f * float(side));
    }
    void cull_and_key() {
        queue.begin(0, cam);
        queue.insert_visible(list, 0, prof);
    }
    void encode() {
        std::vector<const submission_list*> lists{&list};
        frame_context ctx{db, lists, stream, prof};
        ctx.instance_buffer = instances;
        stream.clear();
        queue.encode_instances(ctx);
        stream.begin_pass({});
        queue.encode_draws(ctx);
        stream.end_pass({});
    }
};

void bm_cull_key(benchmark::State& state) {
    queue_bench q(std::uint32_t(state.range(0)));
    tbb::task_arena arena(int(state.range(1)));
    for (auto _ : state) arena.execute([&] { q.cull_and_key(); });
    state.SetItemsProcessed(std::int64_t(state.iterations()) * state.range(0));
    state.counters["visible_jobs"] = double(q.queue.stats().jobs);
}

void bm_encode(benchmark::State& state) {
    queue_bench q(std::uint32_t(state.range(0)));
    tbb::task_arena arena(int(state.range(1)));
    arena.execute([&] {
        q.cull_and_key();
        q.queue.sort(q.prof);
    });
    for (auto _ : state) arena.execute([&] { q.encode(); });
    state.SetItemsProcessed(std::int64_t(state.iterations()) * q.queue.stats().jobs);
    state.counters["visible_jobs"] = double(q.queue.stats().jobs);
}

const int all = int(tbb::info::default_concurrency());

}  // namespace

BENCHMARK(bm_sort_std)->ArgsProduct({{10'000, 100'000, 1'000'000}, {1}})->Unit(benchmark::kMillisecond);
BENCHMARK(bm_sort_tbb)->ArgsProduct({{10'000, 100'000, 1'000'000}, {1, all}})->Unit(benchmark::kMillisecond);
BENCHMARK(bm_sort_radix)->ArgsProduct({{10'000, 100'000, 1'000'000}, {1, all}})->Unit(benchmark::kMillisecond);
BENCHMARK(bm_cull_key)->ArgsProduct({{10'000, 100'000, 1'000'000}, {1, all}})->Unit(benchmark::kMillisecond);
BENCHMARK(bm_encode)->ArgsProduct({{10'000, 100'000, 1'000'000}, {1, all}})->Unit(benchmark::kMillisecond);
BENCHMARK(bm_frame)->ArgsProduct({{10'000, 100'000, 1'000'000}, {1, all}})->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
