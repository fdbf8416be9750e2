// Micro-benchmarks of the frame pipeline's CPU stages (Google Benchmark; not run by ctest):
// culling + keying, the three sorts, and batching + encoding, at 10k, 100k and 1M jobs or
// instances, on one thread and on all cores.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>

#include <tbb/parallel_sort.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>

#include "pace/default_pass.hpp"
#include "pace/null_backend.hpp"
#include "pace/radix_sort.hpp"
#include "pace/sort_key.hpp"
#include "pacemark_scene.hpp"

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

const int all = int(tbb::info::default_concurrency());

}  // namespace

BENCHMARK(bm_sort_std)->ArgsProduct({{10'000, 100'000, 1'000'000}, {1}})->Unit(benchmark::kMillisecond);
BENCHMARK(bm_sort_tbb)->ArgsProduct({{10'000, 100'000, 1'000'000}, {1, all}})->Unit(benchmark::kMillisecond);
BENCHMARK(bm_sort_radix)->ArgsProduct({{10'000, 100'000, 1'000'000}, {1, all}})->Unit(benchmark::kMillisecond);
BENCHMARK(bm_frame)->ArgsProduct({{10'000, 100'000, 1'000'000}, {1, all}})->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
