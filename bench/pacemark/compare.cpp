#include "compare.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "baseline.hpp"
#include "pace/compare/image_diff.hpp"
#include "measure.hpp"
#include "pace/device/backend_registry.hpp"
#include "pace/base/profiler.hpp"
#include "pace/scenes/pacemark_scene.hpp"

namespace pace::pacemark {

namespace {

using clock_type = std::chrono::steady_clock;

double ms_since(clock_type::time_point t) { return std::chrono::duration<double, std::milli>(clock_type::now() - t).count(); }

nlohmann::json mode_json(const summary_stats& s, std::uint32_t visible, std::uint32_t draws) {
    return {{"frame_ms", {{"median", s.median}, {"p95", s.p95}, {"min", s.min}, {"max", s.max}}},
            {"instances_per_s", s.median > 0 ? visible * 1000.0 / s.median : 0.0},
            {"visible_instances", visible},
            {"draw_calls", draws}};
}

// Pixels that differ at all; -1 when the images cannot be compared.
std::size_t differing_pixels(const image_rgba8& a, const image_rgba8& b) {
    auto d = compare::diff(a, b, compare::tolerance::exact());
    return d ? std::size_t(d->differing) : std::size_t(-1);
}

// 0, or 1 when the report cannot be written.
int write_report(const options& o, const nlohmann::json& j) {
    if (o.report.empty()) return 0;
    std::ofstream f(o.report);
    f << j.dump(2) << '\n';
    f.close();  // flushes: a full disk fails here
    if (!f) return fail(1, "--report: cannot write " + o.report);
    return 0;
}

}  // namespace

namespace {

baselines::config baseline_config(const options& o) {
    return {.instances = o.instances, .width = o.width, .height = o.height, .context = o.context, .device = o.device};
}

}  // namespace

int run_baseline(const options& o) {
    const baselines::mode mode = o.mode == "ideal" ? baselines::mode::ideal : baselines::mode::naive;
    auto b = baselines::make_baseline(o.backend, mode, baseline_config(o));
    if (!b) return fail(b.err().code == log_code::invalid_argument ? 2 : 1, b.err().message);
    std::vector<double> times;
    for (std::uint32_t f = 0; f < o.warmup + o.frames; ++f) {
        const auto t = clock_type::now();
        if (status s = (*b)->render(f); !s) return fail(1, s.err().message);
        if (f >= o.warmup) times.push_back(ms_since(t));
    }
    const summary_stats s = summarize(times);
    nlohmann::json j = mode_json(s, (*b)->visible_instances(), (*b)->draw_calls());
    j["schema"] = "pace.pacemark/1";
    j["backend"] = o.backend;
    j["mode"] = o.mode;
    j["instances"] = o.instances;
    j["frames"] = o.frames;
    j["api_errors"] = (*b)->api_errors();
    if (int code = write_report(o, j)) return code;
    if (!o.out.empty()) {
        auto img = (*b)->read_pixels();
        if (!img || !write_png(*img, o.out)) return fail(1, "--out: cannot write " + o.out);
    }
    if (!o.quiet)
        std::printf("pacemark: %s baseline on %s, %u instances, %u frames: median %.3f ms, %u visible, %u draws\n",
                    o.mode.c_str(), o.backend.c_str(), o.instances, o.frames, s.median, (*b)->visible_instances(),
                    (*b)->draw_calls());
    return (*b)->api_errors() ? fail(1, "the baseline met " + o.backend + " API errors") : 0;
}

int run_compare(const options& o) {
    if (!o.mesh.empty()) return fail(2, "--compare draws the box; drop --mesh");
    auto made = make_pace_backend(o, o.backend, {.width = o.width, .height = o.height, .context = o.context, .device = o.device,
                                         .gpu_timers = o.gpu_timers});
    if (!made) return fail(1, made.err().message);
    backend& pace_backend = **made;
    auto s = scene::create(pace_backend, {.instances = o.instances, .width = o.width, .height = o.height});
    if (!s) return fail(1, s.err().message);
    auto ideal = baselines::make_baseline(o.backend, baselines::mode::ideal, baseline_config(o));
    auto naive = baselines::make_baseline(o.backend, baselines::mode::naive, baseline_config(o));
    if (!ideal) return fail(1, ideal.err().message);
    if (!naive) return fail(1, naive.err().message);

    // Interleaved, frame by frame, so all three meet the same machine load; each frame is timed
    // until the device is done with it (pace: render + finish; baselines: draw + wait).
    std::vector<double> tp, ti, tn;
    for (std::uint32_t f = 0; f < o.warmup + o.frames; ++f) {
        auto t = clock_type::now();
        (*s)->set_frame(f);
        if (status st = (*s)->renderer().render(); !st) return fail(1, st.err().message);
        (void)pace_backend.finish();
        const double pace_ms = ms_since(t);
        t = clock_type::now();
        if (status st = (*ideal)->render(f); !st) return fail(1, st.err().message);
        const double ideal_ms = ms_since(t);
        t = clock_type::now();
        if (status st = (*naive)->render(f); !st) return fail(1, st.err().message);
        const double naive_ms = ms_since(t);
        if (f >= o.warmup) tp.push_back(pace_ms), ti.push_back(ideal_ms), tn.push_back(naive_ms);
    }
    const summary_stats sp = summarize(tp), si = summarize(ti), sn = summarize(tn);
    const std::uint32_t visible = (*s)->renderer().stats().visible_instances;
    auto pace_img = pace_backend.read_pixels({});
    auto ideal_img = (*ideal)->read_pixels();
    auto naive_img = (*naive)->read_pixels();
    const std::size_t diff_ideal = pace_img && ideal_img ? differing_pixels(*pace_img, *ideal_img) : std::size_t(-1);
    const std::size_t diff_naive = pace_img && naive_img ? differing_pixels(*pace_img, *naive_img) : std::size_t(-1);

    const double pace_ips = visible * 1000.0 / sp.median;
    const double ideal_ips = (*ideal)->visible_instances() * 1000.0 / si.median;
    const std::string device = pace_backend.device().name + " (" + pace_backend.device().version + ")";
    nlohmann::json j = {
        {"schema", "pace.pacemark/1"},
        {"backend", o.backend},
        {"device", device},
        {"size", {{"width", o.width}, {"height", o.height}}},
        {"instances", o.instances},
        {"frames", o.frames},
        {"warmup", o.warmup},
        {"compare",
         {{"pace", mode_json(sp, visible, std::uint32_t((*s)->renderer().last_stream().counts().draws))},
          {"ideal", mode_json(si, (*ideal)->visible_instances(), (*ideal)->draw_calls())},
          {"naive", mode_json(sn, (*naive)->visible_instances(), (*naive)->draw_calls())},
          {"pace_vs_ideal", pace_ips / ideal_ips},
          {"naive_vs_pace", sn.median / sp.median},
          {"pixels_differing", {{"ideal", diff_ideal}, {"naive", diff_naive}}}}},
    };
    if (int code = write_report(o, j)) return code;
    if (!o.quiet) {
        std::printf("pacemark --compare: %s on %s, %ux%u, %u instances, %u frames each (+%u warm-up), interleaved\n",
                    o.backend.c_str(), pace_backend.device().name.c_str(), o.width, o.height, o.instances, o.frames, o.warmup);
        std::printf("  %-6s median %8.3f ms  p95 %8.3f ms  %6u draws  %10.0f instances/s\n", "pace", sp.median, sp.p95,
                    unsigned((*s)->renderer().last_stream().counts().draws), pace_ips);
        std::printf("  %-6s median %8.3f ms  p95 %8.3f ms  %6u draws  %10.0f instances/s\n", "ideal", si.median, si.p95,
                    (*ideal)->draw_calls(), ideal_ips);
        std::printf("  %-6s median %8.3f ms  p95 %8.3f ms  %6u draws\n", "naive", sn.median, sn.p95, (*naive)->draw_calls());
        std::printf("  pace/ideal instances/s %.3f, naive/pace frame time %.2f; pixels differing from pace: ideal %zu, naive %zu\n",
                    pace_ips / ideal_ips, sn.median / sp.median, diff_ideal, diff_naive);
        if (!o.report.empty()) std::printf("  report %s\n", o.report.c_str());
    }
    return 0;
}

int run_backends(const options& o) {
    struct entry {
        std::string name;
        session ses;
        std::vector<double> times;
    };
    std::vector<entry> entries;
    for (std::size_t at = 0; at <= o.backend.size();) {
        const std::size_t comma = std::min(o.backend.find(',', at), o.backend.size());
        options each = o;  // every backend draws the scene the flags describe, as a single run does
        const std::string entry = o.backend.substr(at, comma - at);
        at = comma + 1;
        // NAME or NAME:CONTEXT (gl:zink beside gl); --context names a gl context otherwise and
        // --device a vk device; other backends render offscreen.
        const std::size_t colon = entry.find(':');
        each.backend = entry.substr(0, colon);
        each.context = colon != std::string::npos ? entry.substr(colon + 1) : each.backend == "gl" ? o.context : "";
        each.device = each.backend == "vk" ? o.device : "";
        auto ses = open_session(each);
        if (!ses) return fail(open_failure_code(ses.err()), ses.err().message);
        configure(ses->s->renderer(), each);
        entries.push_back({entry, std::move(*ses), {}});
    }
    for (std::uint32_t f = 0; f < o.warmup + o.frames; ++f)
        for (entry& e : entries) {
            const auto t = clock_type::now();
            e.ses.s->set_frame(f);
            if (status st = e.ses.s->renderer().render(); !st) return fail(1, e.name + ": " + st.err().message);
            if (status st = e.ses.b->finish(); !st) return fail(1, e.name + ": " + st.err().message);
            if (f >= o.warmup) e.times.push_back(ms_since(t));
        }
    nlohmann::json backends = nlohmann::json::object();
    std::optional<image_rgba8> first_image;
    std::size_t differing = 0;
    std::string each;  // with three or more backends: each one's count after the first
    if (!o.quiet)
        std::printf("pacemark: %zu backends interleaved in one process, %ux%u, %u instances, %u frames each (+%u warm-up)\n",
                    entries.size(), o.width, o.height, o.instances, o.frames, o.warmup);
    for (entry& e : entries) {
        const summary_stats st = summarize(e.times);
        const std::uint32_t visible = e.ses.s->renderer().stats().visible_instances;
        nlohmann::json j = mode_json(st, visible, std::uint32_t(e.ses.s->renderer().last_stream().counts().draws));
        j["device"] = e.ses.b->device().name + " (" + e.ses.b->device().version + ")";
        if (auto img = e.ses.b->read_pixels({})) {
            if (!first_image) {
                first_image = *img;
            } else {
                const std::size_t d = differing_pixels(*first_image, *img);
                differing = d == std::size_t(-1) || differing == std::size_t(-1) ? std::size_t(-1) : differing + d;
                j["pixels_differing"] = d;
                each += (each.empty() ? "" : ", ") + e.name + " " + std::to_string(d);
            }
        }
        const std::uint64_t hash = e.ses.s->renderer().frame_hash();
        j["frame_hash"] = hex64(hash);
        backends[e.name] = j;
        if (!o.quiet)
            std::printf("  %-6s median %8.3f ms  p95 %8.3f ms  %10.0f instances/s  frame hash %s  %s\n", e.name.c_str(), st.median,
                        st.p95, visible * 1000.0 / st.median, hex64(hash).c_str(), e.ses.b->device().name.c_str());
    }
    if (!o.quiet)
        std::printf("  pixels differing from %s's image: %zu (the %s scene)\n", entries.front().name.c_str(), differing, o.scene.c_str());
    if (!o.quiet && entries.size() > 2) std::printf("  of which      %s\n", each.c_str());
    if (int code = write_report(o, {{"schema", "pace.pacemark/1"}, {"scene", o.scene}, {"instances", o.instances}, {"frames", o.frames},
                     {"backends", backends}, {"pixels_differing", differing}}))
        return code;
    return 0;
}

int run_pipelines(const options& o) {
    // Each pipeline gets its own backend and scene. They take turns in blocks of frames, each
    // block rendered back to back and finished, so the threaded pipeline overlaps its frames
    // as it does in use; a frame's time is its block's wall time over the block's frames.
    constexpr std::uint32_t block = 10;
    struct entry {
        std::string pipeline;
        session ses;
        std::vector<double> per_frame_ms;  // one per measured block
        std::uint64_t frame = 0;
    };
    std::vector<entry> entries;
    for (const std::string& p : {o.pipeline.substr(0, o.pipeline.find(',')), o.pipeline.substr(o.pipeline.find(',') + 1)}) {
        options po = o;  // each pipeline draws the scene the flags describe
        po.pipeline = p;
        auto ses = open_session(po);
        if (!ses) return fail(open_failure_code(ses.err()), ses.err().message);
        configure(ses->s->renderer(), po);
        entries.push_back({p, std::move(*ses), {}, 0});
    }
    auto run_block = [&](entry& e, std::uint32_t frames) -> result<double> {
        const auto t = clock_type::now();
        for (std::uint32_t i = 0; i < frames; ++i) {
            e.ses.s->set_frame(e.frame++);
            if (status st = e.ses.s->renderer().render(); !st) return st.err();
        }
        if (status st = e.ses.b->finish(); !st) return st.err();
        return ms_since(t) / frames;
    };
    for (entry& e : entries)
        if (auto w = run_block(e, std::max(1u, o.warmup)); !w) return fail(1, e.pipeline + ": " + w.err().message);
    const std::uint32_t blocks = std::max(1u, (o.frames + block - 1) / block);
    for (std::uint32_t k = 0; k < blocks; ++k)
        for (entry& e : entries) {
            auto ms = run_block(e, block);
            if (!ms) return fail(1, e.pipeline + ": " + ms.err().message);
            e.per_frame_ms.push_back(*ms);
        }
    nlohmann::json pipelines = nlohmann::json::object();
    std::optional<std::uint64_t> first_hash;
    bool same_stream = true;
    if (!o.quiet)
        std::printf("pacemark: %s pipelines on %s, %ux%u, %u instances, %u blocks of %u frames each, alternating\n",
                    o.pipeline.c_str(), o.backend.c_str(), o.width, o.height, o.instances, blocks, block);
    for (entry& e : entries) {
        const summary_stats st = summarize(e.per_frame_ms);
        const std::uint32_t visible = e.ses.s->renderer().stats().visible_instances;
        pipelines[e.pipeline] = {{"frame_ms", {{"median", st.median}, {"min", st.min}, {"max", st.max}}},
                                 {"instances_per_s", st.median > 0 ? visible * 1000.0 / st.median : 0.0}};
        const std::uint64_t h = e.ses.s->renderer().frame_hash();
        if (!first_hash) first_hash = h;
        same_stream &= h == *first_hash;
        if (!o.quiet)
            std::printf("  %-9s median %8.3f ms per frame (blocks: min %.3f, max %.3f)  %10.0f instances/s\n",
                        e.pipeline.c_str(), st.median, st.min, st.max, visible * 1000.0 / st.median);
    }
    const double ratio = summarize(entries[0].per_frame_ms).median / summarize(entries[1].per_frame_ms).median;
    if (!o.quiet)
        std::printf("  %s/%s frame time %.3f; last streams %s\n", entries[0].pipeline.c_str(), entries[1].pipeline.c_str(),
                    ratio, same_stream ? "identical" : "DIFFER");
    if (int code = write_report(o, {{"schema", "pace.pacemark/1"}, {"backend", o.backend}, {"instances", o.instances},
                     {"blocks", blocks}, {"frames_per_block", block}, {"pipelines", pipelines},
                     {"frame_time_ratio", ratio}, {"same_stream", same_stream}}))
        return code;
    return same_stream ? 0 : fail(1, "the two pipelines encoded different streams");
}

}  // namespace pace::pacemark
