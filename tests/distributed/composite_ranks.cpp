// Run under mpirun -np N: every rank composites its layer of a frame made to be hard (odd
// sizes, depths drawn from a few values so that most pixels tie, some never drawn), and rank 0
// checks the result against depth_composite of all the layers in one process, to the byte; then
// the same for tiles. Every rank makes every layer from the same seed, so each knows the answer.
#include <cstdio>
#include <random>
#include <string>

#include "pace/distributed/mpi_compositor.hpp"
#include "pace/distributed/mpi_world.hpp"
#include "pace/distributed/rank_agreement.hpp"

namespace {

pace::depth_frame make_layer(std::uint32_t w, std::uint32_t h, int index) {
    std::mt19937 rng(1234u + unsigned(index));
    pace::depth_frame f{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 4), std::vector<float>(std::size_t(w) * h)};
    const float depths[] = {0.25f, 0.5f, 0.75f, 1.0f};
    for (std::size_t i = 0; i < f.depth.size(); ++i) {
        f.depth[i] = depths[rng() % 4];
        for (int c = 0; c < 4; ++c) f.colour[i * 4 + std::size_t(c)] = std::uint8_t(rng());
    }
    return f;
}

}  // namespace

int main(int argc, char** argv) {
    auto world = pace::mpi_world::init(argc, argv);
    if (!world) {
        std::fprintf(stderr, "composite_ranks: %s\n", world.err().message.c_str());
        return 1;
    }
    const int rank = (*world)->rank(), size = (*world)->size();
    pace::mpi_exchange exchange((*world)->comm(), std::chrono::seconds(30));
    pace::mpi_compositor compositor(exchange, rank, size);
    int failures = 0;
    for (const auto& [w, h] : {std::pair{37u, 23u}, std::pair{64u, 1u}, std::pair{5u, 3u}}) {
        std::vector<pace::depth_frame> layers;
        for (int k = 0; k < size; ++k) layers.push_back(make_layer(w, h, k));
        for (std::uint64_t frame = 0; frame < 3; ++frame) {
            pace::depth_frame mine = layers[std::size_t(rank)];
            pace::image_rgba8 out;
            if (pace::status s = compositor.composite_depth(mine, out, frame); !s) {
                std::fprintf(stderr, "composite_ranks: rank %d: %s\n", rank, s.err().message.c_str());
                (*world)->abort(1);
            }
            if (rank != 0) continue;
            auto expected = pace::depth_composite(layers);
            if (!expected || expected->colour != out.pixels) {
                std::fprintf(stderr, "composite_ranks: %d ranks, %ux%u: the composited frame differs from depth_composite's\n",
                             size, w, h);
                ++failures;
            }
        }
        // Tiles: each rank's columns of layer 0.
        const std::vector<pace::tile_rect> rects = pace::split_into_tiles(w, h, std::uint32_t(size));
        if (rects.size() != std::size_t(size)) continue;  // more ranks than columns
        const pace::tile_rect& r = rects[std::size_t(rank)];
        pace::image_tile tile{r.x, r.y, {r.width, r.height, {}}};
        for (std::uint32_t y = 0; y < r.height; ++y)
            for (std::uint32_t x = 0; x < r.width * 4; ++x)
                tile.image.pixels.push_back(layers[0].colour[(std::size_t(y + r.y) * w + r.x) * 4 + x]);
        pace::image_rgba8 out;
        if (pace::status s = compositor.composite_tiles(tile, w, h, out, 7); !s) {
            std::fprintf(stderr, "composite_ranks: rank %d: %s\n", rank, s.err().message.c_str());
            (*world)->abort(1);
        }
        if (rank == 0 && out.pixels != layers[0].colour) {
            std::fprintf(stderr, "composite_ranks: %d ranks, %ux%u: the tiles differ from the frame\n", size, w, h);
            ++failures;
        }
    }
    // Every rank's word on a failure reaches every other: rank size-1 reports one.
    const pace::status mine = rank == size - 1 && size > 1 ? pace::status(pace::make_error(pace::log_code::io_error, "a test failure"))
                                                           : pace::status{};
    const pace::status agreed = pace::agree(exchange, rank, size, mine, "test step", pace::frame_tag(0, 13));
    const std::string expected = "rank " + std::to_string(size - 1) + ": a test failure";
    if (size > 1 && (agreed || agreed.err().message != expected)) {
        std::fprintf(stderr, "composite_ranks: rank %d: agree gave '%s', not '%s'\n", rank,
                     agreed ? "ok" : agreed.err().message.c_str(), expected.c_str());
        ++failures;
    }
    if (rank == 0 && failures == 0) std::printf("composite_ranks: %d ranks: depth, tiles and agreement as in one process\n", size);
    return failures == 0 ? 0 : 1;
}
