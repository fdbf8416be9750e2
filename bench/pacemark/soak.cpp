#include "soak.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "measure.hpp"
#include "pace/base/resident_memory.hpp"

namespace pace::pacemark {

namespace {

struct sample {
    std::uint64_t frame = 0;
    double seconds = 0;
    std::uint64_t rss_kib = 0;
    std::uint64_t objects = 0;  // live objects the validating layer counts, all kinds
};

std::uint64_t live_objects(backend& b) {
    std::uint64_t n = 0;
    for (const named_count& c : b.details())
        if (c.name.rfind("objects.", 0) == 0) n += c.value;
    return n;
}

}  // namespace

int run_soak(const options& given) {
    options o = given;
    o.validate = true;  // the object counts are the validating layer's
    auto ses = open_session(o);
    if (!ses) {
        std::fprintf(stderr, "pacemark: %s\n", ses.err().message.c_str());
        return 1;
    }
    backend& b = *ses->b;
    renderer& r = ses->s->renderer();
    r.set_threads(o.threads);
    r.set_intermediary_submission(o.intermediary);
    r.set_sort(sort_from(o));
    r.set_culling(o.culling == "gpu" ? culling_mode::gpu : culling_mode::cpu);
    r.set_occlusion(o.occlusion);

    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    const double limit_s = o.soak_minutes * 60.0;
    const std::uint64_t frame_limit = o.frames_given ? o.frames : ~std::uint64_t(0);
    std::vector<sample> samples;
    auto elapsed = [&] { return std::chrono::duration<double>(clock::now() - start).count(); };
    double next_sample = 0;
    const bool tty = isatty(2) != 0;
    std::uint64_t warm_rss = 0;  // resident memory when warm-up ended
    std::uint64_t f = 0;
    for (; f < frame_limit && elapsed() < limit_s; ++f) {
        if (ses->controls && !ses->controls->step()) break;
        ses->s->set_frame(std::uint32_t(f));
        if (status st = r.render(); !st) {
            std::fprintf(stderr, "pacemark: soak frame %llu: %s\n", (unsigned long long)f, st.err().message.c_str());
            return 1;
        }
        (void)b.gpu_times();
        if (elapsed() >= next_sample) {
            (void)b.finish();  // what is in flight is counted where it belongs
            samples.push_back({f + 1, elapsed(), resident_memory_kib(), live_objects(b)});
            // A run that has more than doubled its memory since warm-up has answered: stop it
            // before it takes the machine's memory with it.
            const bool warm = o.frames_given ? f + 1 >= frame_limit / 10 : elapsed() >= limit_s / 10.0;
            if (warm && !warm_rss) warm_rss = samples.back().rss_kib;
            if (warm_rss && samples.back().rss_kib > 2 * warm_rss + (512u << 10)) {
                std::fprintf(stderr, "pacemark: soak stopped at frame %llu: resident memory more than doubled since warm-up\n",
                             (unsigned long long)(f + 1));
                ++f;
                break;
            }
            next_sample += 1.0;  // a sample a second: reading /proc and the counts is cheap
            // A live line on a terminal; a line every twentieth sample otherwise.
            if (!o.quiet && (tty || samples.size() % 20 == 1))
                std::fprintf(stderr, tty ? "\rpacemark: soak frame %llu, %.0f s of %.0f, resident %.1f MiB  "
                                         : "pacemark: soak frame %llu, %.0f s of %.0f, resident %.1f MiB\n",
                             (unsigned long long)(f + 1), elapsed(), limit_s, double(samples.back().rss_kib) / 1024.0);
        }
    }
    if (status st = b.finish(); !st) {
        std::fprintf(stderr, "\npacemark: soak: %s\n", st.err().message.c_str());
        return 1;
    }
    samples.push_back({f, elapsed(), resident_memory_kib(), live_objects(b)});
    if (!o.quiet && tty) std::fprintf(stderr, "\n");
    // Warm-up: the first tenth of the run (caches, pipelines, pools fill); judged from there on.
    // The run ends at its frame count or its time: the tenth is of whichever ended it.
    const bool by_frames = f >= frame_limit || warm_rss != 0;
    std::size_t base = 0;
    while (base + 1 < samples.size() &&
           (by_frames ? samples[base].frame < f / 10 : samples[base].seconds < samples.back().seconds / 10.0))
        ++base;
    const sample& from = samples[base];
    const sample& to = samples.back();
    const double growth = from.rss_kib ? double(std::int64_t(to.rss_kib) - std::int64_t(from.rss_kib)) / double(from.rss_kib) : 0.0;
    const bool objects_flat = from.objects == to.objects;
    const bool ok = growth < 0.02 && objects_flat && b.counters().errors == 0;
    const std::string what = o.scene + " on " + std::string(b.name()) + " (" + o.pipeline + "), " + std::to_string(o.width) +
                             "x" + std::to_string(o.height);
    std::printf("pacemark --soak: %s, %llu frames in %.0f s\n", what.c_str(), (unsigned long long)f, to.seconds);
    std::printf("  resident     %.1f MiB after warm-up (frame %llu), %.1f MiB at the end: %+.2f%%\n",
                double(from.rss_kib) / 1024.0, (unsigned long long)from.frame, double(to.rss_kib) / 1024.0, growth * 100.0);
    std::printf("  objects      %llu live after warm-up, %llu at the end\n", (unsigned long long)from.objects,
                (unsigned long long)to.objects);
    std::printf("  errors       %llu\n", (unsigned long long)b.counters().errors);
    std::printf("  verdict      %s\n", ok ? "flat: memory within 2% and object counts constant after warm-up"
                                          : (!objects_flat ? "GREW: live objects changed" : growth >= 0.02 ? "GREW: resident memory"
                                                                                                           : "FAILED: errors"));
    if (!o.report.empty()) {
        nlohmann::json points = nlohmann::json::array();
        for (const sample& s : samples)
            points.push_back({{"frame", s.frame}, {"seconds", s.seconds}, {"rss_kib", s.rss_kib}, {"objects", s.objects}});
        std::ofstream out(o.report);
        out << nlohmann::json{{"schema", "pace.pacemark.soak/1"}, {"run", what}, {"frames", f}, {"growth", growth},
                              {"objects_flat", objects_flat}, {"flat", ok}, {"samples", points}}
                   .dump(2)
            << '\n';
        out.close();
        if (!out) {
            std::fprintf(stderr, "pacemark: --report: cannot write %s\n", o.report.c_str());
            return 1;
        }
    }
    return ok ? 0 : 1;
}

}  // namespace pace::pacemark
