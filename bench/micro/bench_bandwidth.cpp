// The machine's memory bandwidth (Google Benchmark; not run by ctest), so a stage's time can be
// set beside the bound its bytes give in the same run: bm_bandwidth_copy (memcpy: read and write,
// both counted), bm_bandwidth_read (a sum over 64-bit words) and bm_bandwidth_write (a fill), on
// one thread over 256 MiB, past every cache. Bytes per second are Google Benchmark's
// bytes_per_second counter.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstring>
#include <numeric>
#include <vector>

namespace {

constexpr std::size_t words = (256u << 20) / sizeof(std::uint64_t);

// Touched once before timing, so the pages are the process's and not faulted in while measured.
std::vector<std::uint64_t> buffer(std::uint64_t value) { return std::vector<std::uint64_t>(words, value); }

void bm_bandwidth_copy(benchmark::State& state) {
    const std::vector<std::uint64_t> from = buffer(1);
    std::vector<std::uint64_t> to = buffer(0);
    for (auto _ : state) {
        std::memcpy(to.data(), from.data(), words * sizeof(std::uint64_t));
        benchmark::ClobberMemory();
    }
    state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(2 * words * sizeof(std::uint64_t)));
}

void bm_bandwidth_read(benchmark::State& state) {
    const std::vector<std::uint64_t> from = buffer(3);
    for (auto _ : state) {
        std::uint64_t sum = std::accumulate(from.begin(), from.end(), std::uint64_t(0));
        benchmark::DoNotOptimize(sum);
    }
    state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(words * sizeof(std::uint64_t)));
}

void bm_bandwidth_write(benchmark::State& state) {
    std::vector<std::uint64_t> to = buffer(0);
    std::uint64_t value = 0;
    for (auto _ : state) {
        std::fill(to.begin(), to.end(), ++value);
        benchmark::ClobberMemory();
    }
    state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(words * sizeof(std::uint64_t)));
}

}  // namespace

BENCHMARK(bm_bandwidth_copy)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_bandwidth_read)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_bandwidth_write)->Unit(benchmark::kMillisecond);
