// pacemark: the Pacemark benchmark (thesis chapter 5) on any backend.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <unistd.h>

#include <tbb/global_control.h>
#include <tbb/info.h>

#include "pace/base/budget.hpp"

#include "compare.hpp"
#include "measure.hpp"
#include "options.hpp"
#include "pace/device/backend_registry.hpp"
#include "pace/stream/command_io.hpp"
#include "pace/gl/gl_backend.hpp"
#include "pace/vk/vk_backend.hpp"
#include "pace/scenes/pacemark_scene.hpp"
#include "report.hpp"
#include "devices.hpp"
#ifdef PACE_HAVE_MPI
#include "distributed.hpp"
#endif
#include "soak.hpp"
#include "sweep.hpp"
#include "trace.hpp"

namespace {

using namespace pace;
using namespace pace::pacemark;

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
    auto ses = open_session(o);
    if (!ses) return fail(open_failure_code(ses.err()), ses.err().message);
    backend& b = *ses->b;
    progress bar(o.warmup + o.frames);
    auto m = measure(*ses, o, !o.trace.empty(), [&](std::uint32_t done) { bar.update(done); });
    if (!m) return fail(1, m.err().message);
    const run_result& res = m->result;
    renderer& r = ses->s->renderer();

    int code = 0;
    if (!o.out.empty()) {
        auto pixels = b.read_pixels({});
        if (!pixels) code = fail(1, "--out " + o.out + ": " + pixels.err().message);
        else if (status st = write_png(*pixels, o.out); !st) code = fail(1, st.err().message);
    }
    if (!o.dump_stream.empty()) {
        std::ofstream f(o.dump_stream);
        f << to_text(r.last_stream());
        f.close();  // flushes: a full disk fails here, not silently later
        if (!f) code = fail(1, "--dump-stream: cannot write " + o.dump_stream);
    }
    if (!o.trace.empty())
        if (status st = write_trace(*m, res.backend, o.trace); !st) code = fail(1, st.err().message);
    if (!o.capture.empty()) {
        if (!ses->capture->captured()) {
            code = fail(1, "--capture " + o.capture + ": the run ended before its last frame");
        } else if (status st = capture::save(ses->capture->capture(), o.capture); !st) {
            code = fail(1, "--capture: " + st.err().message);
        } else if (b.name() != "null") {  // the image to compare a replay with
            auto pixels = b.read_pixels({});
            if (!pixels) code = fail(1, "--capture " + o.capture + ": " + pixels.err().message);
            else if (status st = write_png(*pixels, std::filesystem::path(o.capture) / "frame.png"); !st)
                code = fail(1, st.err().message);
        }
    }
    if (!o.report.empty()) {
        std::ofstream f(o.report);
        f << to_json(res).dump(2) << '\n';
        f.close();  // flushes: a full disk fails here, not silently later
        if (!f) code = fail(1, "--report: cannot write " + o.report);
    }
    if (!o.quiet) {
        std::fputs(summary(res).c_str(), stdout);
        if (!o.report.empty() && code == 0) std::printf("  report       %s\n", o.report.c_str());
        if (!o.out.empty() && code == 0) std::printf("  image        %s\n", o.out.c_str());
        if (!o.capture.empty() && code == 0) {
            const capture::frame_capture& c = ses->capture->capture();
            std::printf("  capture      %s (%zu resources, %zu commands; pace-replay %s --backend gl,vk)\n",
                        o.capture.c_str(), c.resources.size(), c.stream.command_count(), o.capture.c_str());
        }
        if (!o.trace.empty() && code == 0) std::printf("  trace        %s (open in https://ui.perfetto.dev or chrome://tracing)\n", o.trace.c_str());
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
    set_memory_budget(o.memory_budget);
    // TBB keeps no more workers than cores unless told: --threads above that is honoured.
    const tbb::global_control workers(tbb::global_control::max_allowed_parallelism,
                                      std::max<std::size_t>(o.threads, std::size_t(tbb::info::default_concurrency())));
    if (o.soak_minutes > 0) return run_soak(o);
    if (!o.distributed.empty()) {
#ifdef PACE_HAVE_MPI
        return run_distributed(o, argc, argv);
#else
        std::fprintf(stderr, "pacemark: --distributed needs Pace built with MPI (Debian: libopenmpi-dev); this build has none\n");
        return 1;
#endif
    }
    if (o.devices > 1) return run_devices(o);
    if (o.compare) return run_compare(o);
    if (!o.sweep_key.empty()) {
        std::string command = "pacemark";
        for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
        return run_sweep(o, command);
    }
    if (o.backend.find(',') != std::string::npos) return run_backends(o);
    if (o.pipeline.find(',') != std::string::npos) return run_pipelines(o);
    if (o.mode != "pace") return run_baseline(o);
    return run(o);
}
