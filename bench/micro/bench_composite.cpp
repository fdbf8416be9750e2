// Micro-benchmark of compositing's per-pixel work (Google Benchmark; not run by ctest): one
// depth_merge of a layer onto another at 1280x720 and 3840x2160, half the pixels taken from the
// layer merged in, and tile_composite of four column tiles. The model of frame time in docs/findings.md
// against ranks takes its per-pixel merge cost from here.
#include <benchmark/benchmark.h>

#include <random>

#include "pace/composite/composite.hpp"

namespace {

pace::depth_frame layer(std::uint32_t w, std::uint32_t h, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> depth(0.0f, 1.0f);
    pace::depth_frame f{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 4), std::vector<float>(std::size_t(w) * h)};
    for (float& d : f.depth) d = depth(rng);
    for (std::uint8_t& c : f.colour) c = std::uint8_t(rng());
    return f;
}

void bm_depth_merge(benchmark::State& state) {
    const auto w = std::uint32_t(state.range(0)), h = std::uint32_t(state.range(1));
    const pace::depth_frame base = layer(w, h, 1), over = layer(w, h, 2);
    pace::depth_frame onto = base;
    for (auto _ : state) {
        state.PauseTiming();
        onto.colour = base.colour;
        onto.depth = base.depth;
        state.ResumeTiming();
        pace::depth_merge(onto.colour, onto.depth, over.colour, over.depth, false);
        benchmark::DoNotOptimize(onto.colour.data());
    }
    const double pixels = double(w) * h;
    state.counters["ns_per_pixel"] = benchmark::Counter(pixels, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(pixels) * 16);  // both layers' colour and depth
}

void bm_tile_composite(benchmark::State& state) {
    const auto w = std::uint32_t(state.range(0)), h = std::uint32_t(state.range(1));
    const pace::depth_frame frame = layer(w, h, 3);
    std::vector<pace::image_tile> tiles;
    for (const pace::tile_rect& r : pace::split_into_tiles(w, h, 4)) {
        pace::image_tile t{r.x, r.y, {r.width, r.height, std::vector<std::uint8_t>(std::size_t(r.width) * r.height * 4)}};
        tiles.push_back(std::move(t));
    }
    pace::image_rgba8 out;
    for (auto _ : state) {
        if (!pace::tile_composite(tiles, w, h, out)) state.SkipWithError("tile_composite failed");
        benchmark::DoNotOptimize(out.pixels.data());
    }
    const double pixels = double(w) * h;
    state.counters["ns_per_pixel"] = benchmark::Counter(pixels, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(bm_depth_merge)->Args({1280, 720})->Args({3840, 2160})->Unit(benchmark::kMillisecond);
BENCHMARK(bm_tile_composite)->Args({1280, 720})->Args({3840, 2160})->Unit(benchmark::kMillisecond);
