#include "sweep.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "measure.hpp"
#include "svg_plot.hpp"

namespace pace::pacemark {

namespace {

// A failure in the middle of the progress line: the line ended first.
int fail_mid_line(int code, const std::string& m) {
    std::fputc('\n', stderr);
    return fail(code, m);
}

// The bar on stderr: points and frames done, elapsed, and an ETA from the frames still to go at
// the rate so far (points with more instances are slower, so it errs low early on).
class sweep_progress {
public:
    sweep_progress(std::size_t points, std::uint64_t frames) : points_(points), frames_(frames), tty_(isatty(2) != 0) {}
    void update(std::size_t point, std::uint64_t frames_done, bool force = false) {
        const auto now = std::chrono::steady_clock::now();
        if (!force && std::chrono::duration<double>(now - last_).count() < (tty_ ? 0.2 : 5.0)) return;
        last_ = now;
        const double elapsed = std::chrono::duration<double>(now - start_).count();
        const double eta = frames_done ? elapsed * double(frames_ - frames_done) / double(frames_done) : 0.0;
        constexpr int width = 30;
        const int filled = int(double(width) * double(frames_done) / double(std::max<std::uint64_t>(1, frames_)));
        std::string bar(std::size_t(filled), '#');
        bar.resize(width, '.');
        std::fprintf(stderr, tty_ ? "\r[%s] point %zu/%zu, frame %llu/%llu, %.0f s elapsed, ETA %.0f s  "
                                  : "[%s] point %zu/%zu, frame %llu/%llu, %.0f s elapsed, ETA %.0f s\n",
                     bar.c_str(), point, points_, (unsigned long long)frames_done, (unsigned long long)frames_, elapsed, eta);
    }
    ~sweep_progress() {
        if (tty_) std::fprintf(stderr, "\n");
    }

private:
    std::size_t points_;
    std::uint64_t frames_;
    bool tty_;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point last_{};
};

double instances_per_s(const run_result& r) {
    return r.frame_ms.median > 0 ? r.visible_instances * 1000.0 / r.frame_ms.median : 0.0;
}

}  // namespace

int run_sweep(const options& o, const std::string& command_line) {
    const std::filesystem::path json_path = o.report.empty() ? "pacemark-sweep.json" : o.report;
    std::filesystem::path csv_path = json_path, svg_path = json_path;
    csv_path.replace_extension(".csv");
    svg_path.replace_extension(".svg");
    std::error_code ec;
    if (json_path.has_parent_path()) std::filesystem::create_directories(json_path.parent_path(), ec);

    const bool by_instances = o.sweep_key == "instances";
    sweep_progress bar(o.sweep_values.size(), std::uint64_t(o.sweep_values.size()) * (o.warmup + o.frames));
    std::vector<run_result> results;
    std::uint64_t frames_before = 0;
    for (std::size_t i = 0; i < o.sweep_values.size(); ++i) {
        options po = o;
        (by_instances ? po.instances : po.threads) = o.sweep_values[i];
        bar.update(i + 1, frames_before, true);
        auto ses = open_session(po);
        if (!ses) return fail_mid_line(ses.err().code == log_code::unknown_backend || ses.err().code == log_code::invalid_argument ? 2 : 1,
                              ses.err().message);
        auto m = measure(*ses, po, false, [&](std::uint32_t done) { bar.update(i + 1, frames_before + done); });
        if (!m) return fail_mid_line(1, o.sweep_key + "=" + std::to_string(o.sweep_values[i]) + ": " + m.err().message);
        frames_before += o.warmup + o.frames;
        results.push_back(std::move(m->result));
    }
    bar.update(o.sweep_values.size(), frames_before, true);

    // JSON: every point's full report.
    nlohmann::json points = nlohmann::json::array();
    for (const run_result& r : results) points.push_back(to_json(r));
    const run_result& first = results.front();
    {
        std::ofstream f(json_path);
        f << nlohmann::json{{"schema", "pace.pacemark.sweep/1"}, {"sweep", o.sweep_key}, {"backend", first.backend},
                            {"device", first.device.name + " (" + first.device.version + ")"}, {"command", command_line},
                            {"points", points}}
                 .dump(2)
          << '\n';
        f.close();  // flushes: a full disk fails here, not silently later
        if (!f) return fail_mid_line(1, "cannot write " + json_path.string());
    }
    // CSV: one row per point.
    {
        std::ofstream f(csv_path);
        f << "instances,threads,visible_instances,frame_ms_median,frame_ms_p95,instances_per_s,triangles_per_s";
        for (std::size_t s = 0; s < stage_count; ++s)
            if (static_cast<stage>(s) != stage::frame) f << ',' << to_string(static_cast<stage>(s)) << "_ms";
        f << ",bottleneck\n";
        for (const run_result& r : results) {
            f << r.opts.instances << ',' << r.threads << ',' << r.visible_instances << ',' << r.frame_ms.median << ','
              << r.frame_ms.p95 << ',' << instances_per_s(r) << ','
              << (r.frame_ms.median > 0 ? double(r.counts.triangles) * 1000.0 / r.frame_ms.median : 0.0);
            for (std::size_t s = 0; s < stage_count; ++s)
                if (static_cast<stage>(s) != stage::frame) f << ',' << r.stage_median_ms[s];
            f << ",\"" << bottleneck(r) << "\"\n";
        }
        f.close();  // flushes: a full disk fails here, not silently later
        if (!f) return fail_mid_line(1, "cannot write " + csv_path.string());
    }
    // SVG: instances/s against instances (thesis figure 5.1), or speedup against threads.
    plot p;
    const std::string where = first.backend + " on " + first.device.name;
    p.footnote = "Pace, " + where + ", " + std::to_string(o.width) + "x" + std::to_string(o.height) + ", " +
                 std::to_string(o.frames) + " frames per point\n" + command_line;
    if (by_instances) {
        p.title = "Pacemark: instances drawn per second against scene size";
        p.x_label = "instances in the scene (log scale)";
        p.y_label = "visible instances drawn per second (median frame)";
        p.log_x = true;
        plot_series s{.name = "pace, " + first.backend, .color = "#1f77b4"};
        for (const run_result& r : results) s.points.emplace_back(double(r.opts.instances), instances_per_s(r));
        p.series.push_back(s);
    } else {
        p.title = "Pacemark: speedup against worker threads";
        p.x_label = "worker threads (--threads)";
        p.integer_x = true;
        p.y_label = "speedup over " + std::to_string(first.threads) + " thread(s), median frame";
        plot_series s{.name = "pace, " + first.backend, .color = "#d62728"};
        plot_series ideal{.name = "linear", .color = "#999", .dashed = true, .labels = false};
        for (const run_result& r : results) {
            s.points.emplace_back(double(r.threads), first.frame_ms.median / r.frame_ms.median);
            ideal.points.emplace_back(double(r.threads), double(r.threads) / double(first.threads));
        }
        p.series.push_back(s);
        p.series.push_back(ideal);
    }
    {
        std::ofstream f(svg_path);
        f << to_svg(p);
        f.close();  // flushes: a full disk fails here, not silently later
        if (!f) return fail_mid_line(1, "cannot write " + svg_path.string());
    }

    if (!o.quiet) {
        std::printf("pacemark --sweep %s: %s, %ux%u, %u frames per point (+%u warm-up)\n", o.sweep_key.c_str(), where.c_str(),
                    o.width, o.height, o.frames, o.warmup);
        std::printf("  %10s %8s %10s %12s %14s  %s\n", "instances", "threads", "visible", "median ms", "instances/s",
                    "bottleneck");
        for (const run_result& r : results)
            std::printf("  %10u %8u %10u %12.3f %14.0f  %s\n", r.opts.instances, r.threads, r.visible_instances,
                        r.frame_ms.median, instances_per_s(r), bottleneck(r).c_str());
        if (by_instances) {
            double lo = INFINITY, hi = 0;
            for (const run_result& r : results)
                if (r.opts.instances >= 8000) lo = std::min(lo, instances_per_s(r)), hi = std::max(hi, instances_per_s(r));
            if (hi > 0) std::printf("  instances/s from 8,000 instances up: max/min %.2f\n", hi / lo);
        } else {
            const run_result& last = results.back();
            std::printf("  speedup at %u threads: %.2f\n", last.threads, first.frame_ms.median / last.frame_ms.median);
        }
        std::printf("  report %s, table %s, plot %s\n", json_path.string().c_str(), csv_path.string().c_str(),
                    svg_path.string().c_str());
    }
    return 0;
}

}  // namespace pace::pacemark
