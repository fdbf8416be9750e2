#include "distributed.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include <sched.h>

#include "pace/device/backend_registry.hpp"
#include "pace/distributed/mpi_compositor.hpp"
#include "pace/distributed/mpi_world.hpp"
#include "pace/distributed/rank_agreement.hpp"
#include "pace/device/render_thread.hpp"
#include "pace/scenes/pacemark_scene.hpp"
#include "devices.hpp"

namespace pace::pacemark {

namespace {

using clock = std::chrono::steady_clock;

double ms_since(clock::time_point t) { return std::chrono::duration<double, std::milli>(clock::now() - t).count(); }

// Message kinds outside a frame's (mpi_compositor uses 1..12; kind 0 is a frame's agreement).
constexpr int setup_kind = 13, block_kind = 14, figures_kind = 15;

// One rank's backend (on its render thread) and its part of the scene.
struct rank_part {
    std::unique_ptr<backend> b;
    std::unique_ptr<device_part> part;
};

result<rank_part> make_part(const options& o, const device_share& share) {
    const backend_options bo{.width = o.width, .height = o.height, .context = o.context, .device = o.device,
                             .validate = o.validate, .gpu_timers = false};
    auto b = render_thread_backend::create([&] { return make_backend(o.backend, bo); });
    if (!b) return b.err();
    const scene_config sc = shared_scene(o);
    auto part = make_device_part(**b, sc, share);
    if (!part) return part.err();
    return rank_part{std::move(*b), std::move(*part)};
}

// A rank's own figures, medians over the measured frames, sent to rank 0 at the end.
struct rank_figures {
    double render_ms = 0, composite_ms = 0, wait_ms = 0;
    double bytes_sent = 0, bytes_received = 0;  // a frame
};

}  // namespace

int run_distributed(const options& o, int& argc, char**& argv) {
    auto started = mpi_world::init(argc, argv);
    if (!started) {
        std::fprintf(stderr, "pacemark: %s\n", started.err().message.c_str());
        return 1;
    }
    const mpi_world& world = **started;
    const int rank = world.rank(), size = world.size();
    const std::string me = "rank " + std::to_string(rank);
    if (o.fault_rank >= size) {
        if (rank == 0)
            std::fprintf(stderr, "pacemark: flag '--fault' names rank %d; the run has ranks 0 to %d\n", o.fault_rank, size - 1);
        return 2;
    }
    const frame_split split = o.distributed == "sort-first" ? frame_split::sort_first : frame_split::sort_last;
    mpi_exchange exchange(world.comm(), std::chrono::milliseconds(std::uint64_t(o.timeout_s * 1000.0)));
    mpi_compositor compositor(exchange, rank, size);
    // A failure every rank agreed on (agree: peer_failed, or this rank's own) ends the run on
    // each, cleanly; a rank that no longer answers (timed_out) or a compositing exchange gone
    // wrong ends it at once (MPI_Abort), naming whom this rank waited on.
    auto end_agreed = [&](const status& s) {
        std::fprintf(stderr, "pacemark: %s: the run ends: %s\n", me.c_str(), s.err().message.c_str());
        if (s.err().code == log_code::timed_out || s.err().code == log_code::io_error) world.abort(1);
        return 1;
    };
    auto end_now = [&](const status& s) {
        std::fprintf(stderr, "pacemark: %s: the run ends: %s\n", me.c_str(), s.err().message.c_str());
        world.abort(1);
        return 1;
    };

    // mpirun binds each of 2 ranks or fewer to one core: the rank's render thread, Mesa's
    // rasterizer threads and its workers then share that core, and its frames take up to twice
    // as long as the machine allows (docs/findings.md, "Several machines (MPI)").
    if (cpu_set_t cpus; sched_getaffinity(0, sizeof cpus, &cpus) == 0) {
        const unsigned bound = unsigned(CPU_COUNT(&cpus)), cores = std::thread::hardware_concurrency();
        if (bound < cores)
            std::fprintf(stderr, "pacemark: %s is bound to %u of this machine's %u cores, and its device and workers share "
                                 "them (mpirun --bind-to none gives each rank the machine)\n",
                         me.c_str(), bound, cores);
    }

    // Each rank its share: sort-last a slab of the instances, sort-first its columns.
    status setup;
    rank_part mine, alone;
    if (size > 16) {
        setup = make_error(log_code::invalid_argument, std::to_string(size) + " ranks (at most 16)");
    } else if (split == frame_split::sort_first && std::uint32_t(size) > o.width) {
        setup = make_error(log_code::invalid_argument, std::to_string(size) + " tiles in a frame " + std::to_string(o.width) + " wide");
    } else if (o.fault_rank == rank && o.fault_kind == "create") {
        setup = make_error(log_code::device_creation_failed, "backend '" + o.backend + "' not created (--fault " +
                                                                 std::to_string(rank) + ":create)");
    } else {
        const std::vector<tile_rect> tiles = split_into_tiles(o.width, o.height, std::uint32_t(size));
        const device_share share{.index = std::uint32_t(rank), .count = std::uint32_t(size), .split = split,
                                 .tile = split == frame_split::sort_first ? tiles[std::size_t(rank)]
                                                                          : tile_rect{0, 0, o.width, o.height}};
        auto p = make_part(o, share);
        if (p) mine = std::move(*p);
        else setup = p.err();
        // Rank 0 also holds the whole scene on a backend of its own: the one-rank frame.
        if (setup && rank == 0) {
            auto a = make_part(o, device_share{});
            if (a) alone = std::move(*a);
            else setup = make_error(a.err().code, "the one-rank scene: " + a.err().message);
        }
    }
    // Building a share takes longer than a frame (a large crowd bakes its impostors, rank 0 builds
    // the whole scene too): the ranks wait ten times the deadline for each other's.
    const std::chrono::milliseconds deadline = exchange.timeout();
    exchange.set_timeout(deadline * 10);
    if (status agreed = agree(exchange, rank, size, setup, "setup", frame_tag(0, setup_kind)); !agreed)
        return end_agreed(agreed);
    exchange.set_timeout(deadline);

    std::vector<double> render_ms, composite_ms, wait_ms, frame_ms, alone_ms;
    double sent = 0, received = 0;
    depth_frame layer;
    image_tile tile;
    image_rgba8 out, alone_image;
    const std::uint32_t total = o.warmup + o.frames;
    clock::time_point submitted;
    // Frame f handed to this rank's device (its render thread draws it from then on).
    auto submit = [&](std::uint64_t f) -> status {
        if (o.fault_rank == rank && f == o.fault_frame) {
            if (o.fault_kind == "die") std::raise(SIGKILL);
            if (o.fault_kind == "hang")
                for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
        }
        mine.part->set_frame(f);
        submitted = clock::now();
        return mine.part->renderer().render();
    };
    // Frame f's pixels read back, into arrays kept from frame to frame: the whole layer
    // (sort-last) or this rank's columns.
    std::unique_ptr<depth_reader> reader = mine.b ? std::make_unique<depth_reader>(*mine.b) : nullptr;
    image_rgba8 frame_colour;
    const tile_rect my_tile = split == frame_split::sort_first
                                  ? split_into_tiles(o.width, o.height, std::uint32_t(size))[std::size_t(rank)]
                                  : tile_rect{0, 0, o.width, o.height};
    auto read = [&]() -> status {
        if (split == frame_split::sort_last) return reader->read(layer);
        if (status s = mine.b->read_pixels_into({}, frame_colour); !s) return s;
        crop_tile(frame_colour, my_tile, tile);
        return {};
    };

    // Blocks of ten frames: distributed, then rank 0 alone, so that both see the machine alike.
    constexpr std::uint32_t block = 10;
    const auto start = clock::now();
    for (std::uint32_t first = 0; first < total; first += block) {
        const std::uint32_t end = std::min(total, first + block);
        status next = submit(first);
        clock::time_point last_done{};
        for (std::uint32_t f = first; f < end; ++f) {
            status got = next;
            if (got) got = read();
            const double drawn = ms_since(submitted);
            // Pipelined: the device draws frame f + 1 while frame f is composited.
            if (got && f + 1 < end) next = submit(f + 1);
            const auto wait_start = clock::now();
            if (status agreed = agree(exchange, rank, size, got, "frame " + std::to_string(f), frame_tag(f, 0)); !agreed)
                return end_agreed(agreed);
            const double waited = ms_since(wait_start);
            const auto composite_start = clock::now();
            const status c = split == frame_split::sort_last ? compositor.composite_depth(layer, out, f)
                                                             : compositor.composite_tiles(tile, o.width, o.height, out, f);
            if (!c) return end_now(c);
            const auto done = clock::now();
            if (f < o.warmup) {
                last_done = done;
                continue;
            }
            render_ms.push_back(drawn);
            wait_ms.push_back(waited);
            composite_ms.push_back(std::chrono::duration<double, std::milli>(done - composite_start).count());
            sent = double(compositor.bytes_sent()), received = double(compositor.bytes_received());
            // Frames apart, in the pipeline's steady state (the block's first frame fills it).
            if (f > first) frame_ms.push_back(std::chrono::duration<double, std::milli>(done - last_done).count());
            last_done = done;
            if (rank == 0 && !o.quiet && (f % 20 == 19 || f + 1 == total))
                std::fprintf(stderr, "pacemark: frame %u/%u, %.0f s elapsed\n", f + 1, total,
                             std::chrono::duration<double>(clock::now() - start).count());
        }
        // Rank 0 alone draws the same frames; the others wait for it.
        status alone_done;
        if (rank == 0)
            for (std::uint32_t f = first; f < end && alone_done; ++f) {
                const auto t0 = clock::now();
                alone.part->set_frame(f);
                alone_done = alone.part->renderer().render();
                if (!alone_done) break;
                // Read back the way the ranks read theirs: into pixels kept from frame to frame.
                alone_done = alone.b->read_pixels_into({}, alone_image);
                if (!alone_done) break;
                if (f >= o.warmup) alone_ms.push_back(ms_since(t0));
            }
        if (!alone_done) alone_done = make_error(alone_done.err().code, "the one-rank frames: " + alone_done.err().message);
        if (status agreed = agree(exchange, rank, size, alone_done, "the one-rank block at frame " + std::to_string(first),
                                  frame_tag(first, block_kind));
            !agreed)
            return end_agreed(agreed);
    }

    // Every rank's figures to rank 0.
    const rank_figures own{median_of(render_ms), median_of(composite_ms), median_of(wait_ms), sent, received};
    std::vector<rank_figures> all(static_cast<std::size_t>(size));
    all[std::size_t(rank)] = own;
    if (rank == 0) {
        for (int p = 1; p < size; ++p)
            if (status s = exchange.receive(&all[std::size_t(p)], sizeof(rank_figures), p, frame_tag(0, figures_kind)); !s)
                return end_now(s);
    } else if (status s = exchange.send(&own, sizeof(rank_figures), 0, frame_tag(0, figures_kind)); !s) {
        return end_now(s);
    }
    if (status s = exchange.wait("the figures to rank 0"); !s) return end_now(s);
    if (rank != 0) return 0;

    const bool equal = out.pixels == alone_image.pixels && out.width == alone_image.width;
    // Where they differ, how much: two surfaces of different ranks at the same depth are decided
    // by rank here and by draw order in one process (docs/findings.md, "Several machines (MPI)").
    std::size_t different = 0;
    if (out.pixels.size() == alone_image.pixels.size())
        for (std::size_t i = 0; i < out.pixels.size(); i += 4)
            different += !std::equal(out.pixels.begin() + std::ptrdiff_t(i), out.pixels.begin() + std::ptrdiff_t(i + 4),
                                     alone_image.pixels.begin() + std::ptrdiff_t(i));
    else
        different = std::size_t(o.width) * o.height;
    const double many = median_of(frame_ms), one = median_of(alone_ms);
    const char* how = split == frame_split::sort_first ? "tiles gathered"
                      : is_power_of_two(size)          ? "binary swap"
                                                       : "direct send";
    nlohmann::json report = {
        {"schema", "pace.pacemark.distributed/1"},
        {"backend", o.backend},
        {"scene", o.scene},
        {"split", to_string(split)},
        {"compositing", how},
        {"ranks", size},
        {"instances", o.instances},
        {"size", std::to_string(o.width) + "x" + std::to_string(o.height)},
        {"frames", o.frames},
        {"frame_ms", {{"one_rank", one}, {"ranks", many}}},
        {"ratio_to_one_rank", one > 0 ? many / one : 0.0},
        {"image_equal_to_one_rank", equal},
        {"pixels_different_from_one_rank", different},
    };
    for (int p = 0; p < size; ++p) {
        const rank_figures& r = all[std::size_t(p)];
        report["per_rank"].push_back({{"rank", p},
                                      {"render_ms", r.render_ms},
                                      {"composite_ms", r.composite_ms},
                                      {"wait_for_slowest_ms", r.wait_ms},
                                      {"bytes_sent_per_frame", r.bytes_sent},
                                      {"bytes_received_per_frame", r.bytes_received}});
    }
    if (!o.quiet) {
        std::printf("pacemark: %d ranks, %s (%s), %s, %s, %u instances, %ux%u: frame %.2f ms (one rank %.2f ms, ratio %.2f), "
                    "image %s%s\n",
                    size, std::string(to_string(split)).c_str(), how, o.backend.c_str(), o.scene.c_str(), o.instances,
                    o.width, o.height, many, one, one > 0 ? many / one : 0.0,
                    equal ? "equal to one rank's" : "DIFFERENT from one rank's",
                    equal ? "" : (" in " + std::to_string(different) + " pixels").c_str());
        for (int p = 0; p < size; ++p) {
            const rank_figures& r = all[std::size_t(p)];
            std::printf("  rank %d: render %.2f ms, composite %.2f ms, wait for the slowest %.2f ms, sent %.2f MiB, "
                        "received %.2f MiB a frame\n",
                        p, r.render_ms, r.composite_ms, r.wait_ms, r.bytes_sent / (1 << 20), r.bytes_received / (1 << 20));
        }
    }
    if (!write_outputs(o, report, out)) return 1;
    return equal ? 0 : 1;
}

}  // namespace pace::pacemark
