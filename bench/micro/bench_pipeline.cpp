// Micro-benchmarks of the frame pipeline's CPU stages (Google Benchmark; not run by ctest):
// culling + keying (with each stage's own time as a counter), the three sorts of the queue's
// order words, building the culling grid, batching + encoding, and the whole CPU frame, at 10k,
// 100k and 1M instances, on one thread and on all cores; and a crowd's update after the frame's
// reads, in order or gathered.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>

#include <tbb/parallel_sort.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>

#include "pace/frame/cull_grid.hpp"
#include "pace/passes/default_pass.hpp"
#include "pace/device/null_backend.hpp"
#include "pace/base/parallel.hpp"
#include "pace/frame/radix_sort.hpp"
#include "pace/frame/render_queue.hpp"
#include "pace/frame/instance.hpp"
#include "pace/frame/sort_key.hpp"
#include "pace/scenes/pacemark_scene.hpp"

namespace {

using namespace pace;

std::vector<std::uint64_t> pacemark_like_words(std::size_t n) {
    // The queue's order words: a 24-bit depth over the visible index, one per visible transform.
    std::mt19937_64 rng(7);
    std::vector<std::uint64_t> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = (rng() & 0xffffff) << 32 | i;
    return v;
}

void bm_sort(benchmark::State& state, sort_algorithm algorithm) {
    const auto n = std::size_t(state.range(0));
    const std::vector<std::uint64_t> input = pacemark_like_words(n);
    std::vector<std::uint64_t> v(n), scratch(n);
    tbb::task_arena arena(int(state.range(1)));
    for (auto _ : state) {
        std::copy(input.begin(), input.end(), v.begin());
        arena.execute([&] {
            switch (algorithm) {
                case sort_algorithm::std_sort: std::sort(v.begin(), v.end()); break;
                case sort_algorithm::tbb_sort: tbb::parallel_sort(v.begin(), v.end()); break;
                case sort_algorithm::radix: radix_sort(v, scratch, 0x00ffffff00000000ull); break;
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
    std::span<std::byte> memory;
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
        // Mapped, as the renderer's: the encoder writes the instance records in place.
        instances = *b->create_buffer({.name = "instances", .kind = buffer_kind::instance,
                                       .usage = buffer_usage::mapped, .size = std::size_t(n) * instance_stride});
        memory = *b->map_buffer(instances);
        cam.look_at(glm::vec3(0.0f), pacemark::view_direction(0));
        cam.set_perspective(glm::radians(60.0f), 16.0f / 9.0f, 0.1f, 4.0f * float(side));
    }
    void cull_and_key() {
        queue.begin(0, cam);
        queue.insert_visible(list, 0, prof);
    }
    void encode() {
        std::vector<const submission_list*> lists{&list};
        frame_context ctx{db, lists, {}, stream, prof};
        ctx.instance_buffer = instances;
        ctx.instance_memory = memory;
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
    arena.execute([&] { q.cull_and_key(); });  // builds the list's grid, once
    q.prof.reset();
    for (auto _ : state) {
        arena.execute([&] { q.cull_and_key(); });
        q.prof.end_frame();
    }
    state.SetItemsProcessed(std::int64_t(state.iterations()) * state.range(0));
    state.counters["visible"] = double(q.queue.stats().visible_transforms);
    state.counters["cull_ms"] = summarize(q.prof.samples(stage::cull)).median;
    state.counters["key_ms"] = summarize(q.prof.samples(stage::key)).median;
}

// The per-sphere test over every sphere of the list (what a list without a grid, or one that
// changed since the last frame, is culled with).
void bm_cull_flat(benchmark::State& state) {
    queue_bench q(std::uint32_t(state.range(0)));
    const sphere_soa s{q.list.sphere_x().data(), q.list.sphere_y().data(), q.list.sphere_z().data(),
                       q.list.sphere_r().data(), q.list.transform_count()};
    std::vector<std::uint8_t> mask(s.count);
    const frustum_planes planes = q.cam.get_frustum().planes;
    tbb::task_arena arena(int(state.range(1)));
    constexpr std::size_t chunk = std::size_t(1) << 14;
    for (auto _ : state)
        arena.execute([&] {
            pace::parallel_for(std::size_t(0), (s.count + chunk - 1) / chunk, [&](std::size_t c) {
                cull_spheres(planes, s, c * chunk, std::min(s.count, (c + 1) * chunk), mask.data());
            });
        });
    benchmark::DoNotOptimize(mask.data());
    state.SetItemsProcessed(std::int64_t(state.iterations()) * state.range(0));
}

// Building the list's culling grid from its spheres: what moving instances would pay each frame
// if the grid were rebuilt rather than kept current.
void bm_grid_build(benchmark::State& state) {
    queue_bench q(std::uint32_t(state.range(0)));
    const sphere_soa s{q.list.sphere_x().data(), q.list.sphere_y().data(), q.list.sphere_z().data(),
                       q.list.sphere_r().data(), q.list.transform_count()};
    cull_grid grid;
    tbb::task_arena arena(int(state.range(1)));
    for (auto _ : state) arena.execute([&] { grid.build(s); });
    state.SetItemsProcessed(std::int64_t(state.iterations()) * state.range(0));
    state.counters["cells"] = double(grid.cell_count());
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
    state.counters["instances_written"] = double(q.queue.stats().instances_written);
}

// A crowd's update (positions stepped by velocities, the crowd scene's loop without the turn)
// after the frame last read its arrays: in index order, in contiguous chunks (what the cull and
// key stages do), or gathered in a scattered order across the threads (what a copy in draw order
// does). Arg 2 picks which. A gathered array's lines sit on both cores, and the update's writes
// must take each back from the other: on two threads it can cost more than on one.
void bm_update_after_read(benchmark::State& state) {
    const auto n = std::size_t(state.range(0));
    const bool gathered = state.range(2) != 0;
    std::vector<glm::vec3> p(n, glm::vec3(0.0f));
    std::vector<float> vx(n, 0.01f), vz(n, 0.02f);
    tbb::task_arena arena(int(state.range(1)));
    constexpr std::size_t chunk = std::size_t(1) << 14, line = 64;
    std::vector<float> sums(n / line + 1);
    for (auto _ : state) {
        state.PauseTiming();
        arena.execute([&] {
            pace::parallel_for(std::size_t(0), n / line, [&](std::size_t c) {
                // Gathered: 64-agent runs in a scattered (multiplicative hash) order.
                const std::size_t b = gathered ? (c * 2654435761u) % (n / line) : c;
                float a = 0;
                for (std::size_t i = b * line; i < (b + 1) * line; ++i) a += p[i].x + vx[i];
                sums[c] = a;
            });
        });
        state.ResumeTiming();
        arena.execute([&] {
            pace::parallel_for(std::size_t(0), (n + chunk - 1) / chunk, [&](std::size_t c) {
                for (std::size_t i = c * chunk, e = std::min(n, (c + 1) * chunk); i < e; ++i) {
                    p[i].x += vx[i];
                    p[i].z += vz[i];
                }
            });
        });
    }
    benchmark::DoNotOptimize(p.data());
    benchmark::DoNotOptimize(sums.data());
    state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(n));
}

const int all = int(tbb::info::default_concurrency());

}  // namespace

BENCHMARK(bm_sort_std)->ArgsProduct({{10'000, 100'000, 1'000'000}, {1}})->Unit(benchmark::kMillisecond);
BENCHMARK(bm_sort_tbb)->ArgsProduct({{10'000, 100'000, 1'000'000}, {1, all}})->Unit(benchmark::kMillisecond);
BENCHMARK(bm_sort_radix)->ArgsProduct({{10'000, 100'000, 1'000'000}, {1, all}})->Unit(benchmark::kMillisecond);
BENCHMARK(bm_cull_key)->ArgsProduct({{10'000, 100'000, 1'000'000}, {1, all}})->Unit(benchmark::kMillisecond);
BENCHMARK(bm_cull_flat)->ArgsProduct({{10'000, 100'000, 1'000'000}, {1, all}})->Unit(benchmark::kMillisecond);
BENCHMARK(bm_grid_build)->ArgsProduct({{10'000, 100'000, 1'000'000}, {1, all}})->Unit(benchmark::kMillisecond);
BENCHMARK(bm_encode)->ArgsProduct({{10'000, 100'000, 1'000'000}, {1, all}})->Unit(benchmark::kMillisecond);
BENCHMARK(bm_frame)->ArgsProduct({{10'000, 100'000, 1'000'000}, {1, all}})->Unit(benchmark::kMillisecond);
BENCHMARK(bm_update_after_read)->ArgsProduct({{1'000'000}, {1, all}, {0, 1}})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
