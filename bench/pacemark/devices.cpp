#include "devices.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "pace/device/backend_registry.hpp"
#include "pace/composite/multi_device.hpp"
#include "pace/scenes/pacemark_scene.hpp"

namespace pace::pacemark {

namespace {

struct run_figures {
    std::vector<double> frame_ms, composite_ms;
    std::vector<std::vector<double>> device_ms;
    std::uint64_t bytes = 0;
    depth_frame last;
};

}  // namespace

double median_of(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

bool write_outputs(const options& o, const nlohmann::json& report, const image_rgba8& frame) {
    if (!o.report.empty()) {
        std::ofstream f(o.report);
        f << report.dump(2) << "\n";
        if (!f) {
            std::fprintf(stderr, "pacemark: cannot write the report '%s'\n", o.report.c_str());
            return false;
        }
    }
    if (!o.out.empty())
        if (status s = write_png(frame, o.out); !s) {
            std::fprintf(stderr, "pacemark: %s\n", s.err().message.c_str());
            return false;
        }
    return true;
}

scene_config shared_scene(const options& o) {
    scene_config sc{.instances = o.instances, .width = o.width, .height = o.height, .mesh_path = o.mesh,
                    .crowd_scene = o.scene == "crowd", .orbit = o.orbit, .lod = o.lod, .lod_pixels = o.lod_pixels,
                    .impostor_views = o.impostor_views, .impostor_elevations = o.impostor_elevations, .animation = o.animation,
                    .show_skeleton = o.show_skeleton, .bake_rate = o.bake_rate, .buildings = o.buildings};
    sc.metallic_roughness = o.shading == "pbr";
    return sc;
}

int run_devices(const options& o) {
    const frame_split split = o.split == "sort-first" ? frame_split::sort_first : frame_split::sort_last;
    const backend_options bo{.width = o.width, .height = o.height, .context = o.context, .device = o.device,
                             .validate = o.validate, .gpu_timers = false};
    auto make = [&](std::uint32_t) { return make_backend(o.backend, bo); };
    const scene_config sc = shared_scene(o);
    auto part = [&](backend& b, const device_share& share) { return make_device_part(b, sc, share); };
    std::unique_ptr<multi_device> runs[2];
    for (int k = 0; k < 2; ++k) {
        auto m = multi_device::create(k == 0 ? 1 : o.devices, split, o.width, o.height, make, part);
        if (!m) {
            std::fprintf(stderr, "pacemark: %s\n", m.err().message.c_str());
            return 1;
        }
        runs[k] = std::move(*m);
    }
    run_figures figures[2];
    figures[1].device_ms.resize(o.devices);
    figures[0].device_ms.resize(1);
    using clock = std::chrono::steady_clock;
    const std::uint32_t total = o.warmup + o.frames;
    // Blocks of ten frames each way, so that both see the machine alike.
    constexpr std::uint32_t block = 10;
    const auto start = clock::now();
    for (std::uint32_t first = 0; first < total; first += block)
        for (int k = 0; k < 2; ++k)
            for (std::uint32_t f = first; f < std::min(total, first + block); ++f) {
                const auto t0 = clock::now();
                if (status done = runs[k]->render(f); !done) {
                    std::fprintf(stderr, "pacemark: frame %u: %s\n", f, done.err().message.c_str());
                    return 1;
                }
                const double ms = std::chrono::duration<double, std::milli>(clock::now() - t0).count();
                run_figures& r = figures[k];
                if (f + 1 == total) r.last = runs[k]->frame();
                if (f < o.warmup) continue;
                r.frame_ms.push_back(ms);
                const multi_device::timings& t = runs[k]->last_timings();
                r.composite_ms.push_back(t.composite_ms);
                for (std::size_t d = 0; d < t.device_ms.size(); ++d) r.device_ms[d].push_back(t.device_ms[d]);
                r.bytes = t.bytes;
                if (!o.quiet && k == 1 && (f % 20 == 19 || f + 1 == total))
                    std::fprintf(stderr, "pacemark: frame %u/%u, %.0f s elapsed\n", f + 1, total,
                                 std::chrono::duration<double>(clock::now() - start).count());
            }
    const bool equal = figures[0].last.colour == figures[1].last.colour;
    const double one = median_of(figures[0].frame_ms), many = median_of(figures[1].frame_ms);
    nlohmann::json report = {
        {"schema", "pace.pacemark.devices/1"},
        {"backend", o.backend},
        {"scene", o.scene},
        {"split", to_string(split)},
        {"devices", o.devices},
        {"instances", o.instances},
        {"size", std::to_string(o.width) + "x" + std::to_string(o.height)},
        {"frames", o.frames},
        {"frame_ms", {{"one_device", one}, {"devices", many}}},
        {"ratio_to_one_device", one > 0 ? many / one : 0.0},
        {"composite_ms", median_of(figures[1].composite_ms)},
        {"bytes_per_frame", figures[1].bytes},
        {"image_equal_to_one_device", equal},
    };
    for (std::size_t d = 0; d < figures[1].device_ms.size(); ++d)
        report["device_ms"].push_back(median_of(figures[1].device_ms[d]));
    if (!o.quiet) {
        std::printf("pacemark: %u devices, %s, %s, %u instances, %ux%u: frame %.2f ms (one device %.2f ms, ratio %.2f), "
                    "composite %.2f ms, %.1f MiB read back a frame, image %s\n",
                    o.devices, std::string(to_string(split)).c_str(), o.backend.c_str(), o.instances, o.width, o.height, many,
                    one, one > 0 ? many / one : 0.0, median_of(figures[1].composite_ms), double(figures[1].bytes) / (1 << 20),
                    equal ? "equal to one device's" : "DIFFERENT from one device's");
        for (std::size_t d = 0; d < figures[1].device_ms.size(); ++d)
            std::printf("  device %zu: its pixels after %.2f ms\n", d, median_of(figures[1].device_ms[d]));
    }
    if (!write_outputs(o, report, figures[1].last.image())) return 1;
    return equal ? 0 : 1;
}

}  // namespace pace::pacemark
