// pacemark: the Pacemark benchmark (thesis chapter 5) on any backend.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <unistd.h>

#include <tbb/global_control.h>
#include <tbb/info.h>

#include "compare.hpp"
#include "options.hpp"
#include "pace/backend_registry.hpp"
#include "pace/command_io.hpp"
#include "pace/gl/gl_backend.hpp"
#include "pace/vk/vk_backend.hpp"
#include "pacemark_scene.hpp"
#include "report.hpp"

namespace {

using namespace pace;
using namespace pace::pacemark;

int fail(int code, const std::string& message) {
    std::fprintf(stderr, "pacemark: %s\n", message.c_str());
    return code;
}

int list_backends() {
    for (const backend_entry* e : registered_backends()) {
        std::printf("%-6s %s\n", e->name.c_str(), e->description.c_str());
        if (e->probe)
            for (const std::string& line : e->probe()) std::printf("       %s\n", line.c_str());
    }
    return 0;
}

// Progress on stderr: a live line on a terminal, a line every few seconds otherwise.
class progress {
public:
    explicit progress(std::uint32_t total) : total_(total), tty_(isatty(2) != 0) {}
    void update(std::uint32_t done) {
        const auto now = std::chrono::steady_clock::now();
        const double since = std::chrono::duration<double>(now - last_).count();
        const double elapsed = std::chrono::duration<double>(now - start_).count();
        if (since < (tty_ ? 0.2 : 5.0) || elapsed < 1.0) return;
        last_ = now;
        const double eta = done ? elapsed * double(total_ - done) / double(done) : 0.0;
        std::fprintf(stderr, tty_ ? "\rpacemark: frame %u/%u, %.0f s elapsed, ETA %.0f s  " :
                                    "pacemark: frame %u/%u, %.0f s elapsed, ETA %.0f s\n",
                     done, total_, elapsed, eta);
        shown_ = true;
    }
    ~progress() {
        if (shown_ && tty_) std::fprintf(stderr, "\n");
    }

private:
    std::uint32_t total_;
    bool tty_;
    bool shown_ = false;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point last_ = start_;
};

int run(const options& o) {
    const auto wall_start = std::chrono::steady_clock::now();
    backend_options bo{.width = o.width, .height = o.height, .context = o.context, .device = o.device,
                       .gpu_timers = o.gpu_timers};
    auto made = make_backend(o.backend, bo);
    if (!made) {
        // An unknown backend or context is a bad command line; a device that fails is not.
        const bool usage_error = made.err().code == log_code::unknown_backend || made.err().code == log_code::invalid_argument;
        return fail(usage_error ? 2 : 1, made.err().message);
    }
    backend& b = **made;

    auto created = scene::create(b, {.instances = o.instances, .width = o.width, .height = o.height, .mesh_path = o.mesh});
    if (!created) return fail(1, created.err().message);
    scene& s = **created;
    renderer& r = s.renderer();
    r.set_threads(o.threads);
    r.set_sort(o.sort == "std" ? sort_algorithm::std_sort : o.sort == "tbb" ? sort_algorithm::tbb_sort : sort_algorithm::radix);

    const std::uint32_t total = o.warmup + o.frames;
    progress bar(total);
    for (std::uint32_t f = 0; f < total; ++f) {
        if (f == o.warmup) r.profiler().reset();
        s.set_frame(f);
        if (status st = r.render(); !st) return fail(1, "frame " + std::to_string(f) + ": " + st.err().message);
        // GPU timings arrive a few frames late; each frame records the latest available.
        double gpu_ms = 0;
        for (const gpu_pass_time& t : b.gpu_times()) gpu_ms += t.ms;
        r.profiler().add_to_last(stage::gpu, gpu_ms);
        bar.update(f + 1);
    }
    if (status st = b.finish(); !st) return fail(1, st.err().message);

    run_result res;
    res.opts = o;
    res.backend = std::string(b.name());
    res.device = b.device();
    res.visible_instances = r.stats().visible_instances;
    res.jobs = r.stats().jobs;
    res.counts = r.last_stream().counts();
    res.stream_hash = r.last_stream().hash();
    res.threads = r.threads();
    res.frame_ms = summarize(r.profiler().samples(stage::frame));
    for (std::size_t st = 0; st < stage_count; ++st)
        res.stage_median_ms[st] = summarize(r.profiler().samples(static_cast<stage>(st))).median;
    res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

    int code = 0;
    if (!o.out.empty()) {
        auto pixels = b.read_pixels({});
        if (!pixels) code = fail(1, "--out " + o.out + ": " + pixels.err().message);
        else if (status st = write_png(*pixels, o.out); !st) code = fail(1, st.err().message);
    }
    if (!o.dump_stream.empty()) {
        std::ofstream f(o.dump_stream);
        f << to_text(r.last_stream());
        if (!f) code = fail(1, "--dump-stream: cannot write " + o.dump_stream);
    }
    if (!o.report.empty()) {
        std::ofstream f(o.report);
        f << to_json(res).dump(2) << '\n';
        if (!f) code = fail(1, "--report: cannot write " + o.report);
    }
    if (!o.quiet) {
        std::fputs(summary(res).c_str(), stdout);
        if (!o.report.empty() && code == 0) std::printf("  report       %s\n", o.report.c_str());
        if (!o.out.empty() && code == 0) std::printf("  image        %s\n", o.out.c_str());
    }
    return code;
}

}  // namespace

int main(int argc, char** argv) {
    pace::gl::register_gl_backend();
    pace::vk::register_vk_backend();
    const parse_outcome parsed = parse_options(std::vector<std::string>(argv + 1, argv + argc));
    if (!parsed.opts) {
        std::fprintf(stderr, "pacemark: %s\n\n%s", parsed.error.c_str(), usage().c_str());
        return 2;
    }
    const options& o = *parsed.opts;
    if (o.help) {
        std::fputs(usage().c_str(), stdout);
        return 0;
    }
    if (o.list_backends) return list_backends();
    // TBB keeps no more workers than cores unless told: --threads above that is honoured.
    const tbb::global_control workers(tbb::global_control::max_allowed_parallelism,
                                      std::max<std::size_t>(o.threads, std::size_t(tbb::info::default_concurrency())));
    if (o.compare) return run_compare(o);
    if (o.backend.find(',') != std::string::npos) return run_backends(o);
    if (o.mode != "pace") return run_baseline(o);
    return run(o);
}
