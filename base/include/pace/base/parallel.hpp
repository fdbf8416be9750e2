/// \file
/// Pace's fork-join loop: body(i) for every i in [begin, end), in parallel on the threads of the
/// current TBB arena (the renderer's --threads), returning when all are done. Bodies must not
/// depend on one another; callers split work into fixed chunks so results never depend on the
/// thread count.
#pragma once

#include <cstddef>

#if defined(__SANITIZE_THREAD__)
#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

#include <tbb/task_arena.h>
#else
#include <tbb/parallel_for.h>
#endif

namespace pace {

/// Calls body(i) for every i in [begin, end) on the current task arena, in chunks.
template <class Body>
void parallel_for(std::size_t begin, std::size_t end, const Body& body) {
#if defined(__SANITIZE_THREAD__)
    // Debian's libtbb is not built with ThreadSanitizer, so TSan cannot see the ordering TBB's
    // scheduler gives (a task starts after its spawn, the caller goes on after every task) and
    // reports races that cannot happen. In a TSan build the same bodies run on plain threads,
    // as many as the arena would use, each taking the next index: TSan sees every edge, and a
    // race between two bodies is still a race between two threads.
    if (end <= begin) return;
    const std::size_t threads = std::min<std::size_t>(end - begin, std::size_t(std::max(1, tbb::this_task_arena::max_concurrency())));
    std::atomic<std::size_t> next{begin};
    auto work = [&] {
        for (std::size_t i = next.fetch_add(1); i < end; i = next.fetch_add(1)) body(i);
    };
    std::vector<std::thread> helpers;
    for (std::size_t t = 1; t < threads; ++t) helpers.emplace_back(work);
    work();
    for (std::thread& h : helpers) h.join();
#else
    tbb::parallel_for(begin, end, body, tbb::static_partitioner{});
#endif
}

}  // namespace pace
