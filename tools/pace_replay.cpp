// pace-replay: replays a frame captured with `pacemark --capture DIR` on any backend, through
// the validating layer: a frame captured on one API is drawn, compared and timed on another.
//   exit 0: replayed without an error; 1: a run-time failure (the capture, a backend, the
//   output, an error while replaying); 2: a bad command line.
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pace/base/budget.hpp"
#include "pace/device/backend_registry.hpp"
#include "pace/capture/capture.hpp"
#include "pace/capture/replay.hpp"
#include "pace/compare/image_diff.hpp"
#include "pace/gl/gl_backend.hpp"
#include "pace/base/image.hpp"
#include "pace/vk/vk_backend.hpp"
#include "split_list.hpp"

namespace {

constexpr const char* usage_text =
    "usage: pace-replay DIR [options]\n"
    "\n"
    "Replays the frame captured in DIR (pacemark --capture DIR): makes its resources again on the\n"
    "backend, runs its stream through the validating layer, and says how long a frame takes and\n"
    "how its image compares with the one taken where it was captured (DIR/frame.png).\n"
    "\n"
    "  --backend NAME      gl (default), vk or null; a list (gl,vk) replays on each in turn\n"
    "  --context NAME      gl: osmesa (default), egl or zink\n"
    "  --device N|NAME     vk: the device to use\n"
    "  --frames N          run the frame N times, each timed to completion (default 1; 1..100000)\n"
    "  --out PNG           write the last frame's image (with a list of backends, PNG-NAME.png each;\n"
    "                      the null backend draws none)\n"
    "  --memory-budget SIZE the most the capture and each backend may hold, e.g. 512M or 2G\n"
    "                      (default: 1/32 of physical memory, at least 256M)\n"
    "  --help              this text\n"
    "\n"
    "exit status: 0 replayed without an error, 1 run-time failure, 2 bad command line\n";

int bad(const std::string& message) {
    std::fprintf(stderr, "pace-replay: %s\n", message.c_str());
    return 2;
}

int failed(const std::string& message) {
    std::fprintf(stderr, "pace-replay: %s\n", message.c_str());
    return 1;
}

std::string out_path(const std::string& out, const std::string& backend, bool several) {
    if (!several) return out;
    const std::filesystem::path p(out);
    return (p.parent_path() / (p.stem().string() + "-" + backend + p.extension().string())).string();
}

}  // namespace

int main(int argc, char** argv) {
    using namespace pace;
    std::string dir, backends = "gl", context, device, out;
    std::uint32_t frames = 1;
    for (int i = 1; i < argc; ++i) {
        const std::string_view a = argv[i];
        auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
        if (a == "--help" || a == "-h") {
            std::fputs(usage_text, stdout);
            return 0;
        } else if (a == "--backend" || a == "--context" || a == "--device" || a == "--frames" || a == "--out" ||
                   a == "--memory-budget") {
            const char* v = value();
            if (!v) return bad("flag '" + std::string(a) + "' needs a value");
            const std::string_view sv = v;
            if (a == "--memory-budget") {
                auto bytes = parse_bytes(sv);
                if (!bytes || *bytes < (16ull << 20))
                    return bad("flag '--memory-budget' expects a size of at least 16M, e.g. 512M or 2G, got '" + std::string(sv) + "'");
                set_memory_budget(*bytes);
            } else if (a == "--frames") {
                const auto [end, ec] = std::from_chars(sv.data(), sv.data() + sv.size(), frames);
                if (ec != std::errc{} || end != sv.data() + sv.size() || frames < 1 || frames > 100000)
                    return bad("flag '--frames' expects a whole number from 1 to 100000, got '" + std::string(sv) + "'");
            } else {
                (a == "--backend" ? backends : a == "--context" ? context : a == "--device" ? device : out) = v;
            }
        } else if (a.starts_with("-")) {
            return bad("unknown flag '" + std::string(a) + "' (see --help)");
        } else if (dir.empty()) {
            dir = a;
        } else {
            return bad("one capture folder, got '" + dir + "' and '" + std::string(a) + "'");
        }
    }
    if (dir.empty()) return bad("no capture folder given (see --help)");
    gl::register_gl_backend();
    vk::register_vk_backend();
    const std::vector<std::string> names = split_list(backends);
    if (names.empty()) return bad("flag '--backend' needs at least one name");
    for (const std::string& n : names) {
        bool known = false;
        for (const backend_entry* e : registered_backends()) known |= e->name == n;
        if (!known) return bad("flag '--backend': unknown backend '" + n + "'; available: " + backend_names());
        if (n == "null" && !out.empty()) return bad("flag '--out': the null backend draws nothing, so it has no image to write");
    }

    auto capture = capture::load(dir);
    if (!capture) return failed(capture.err().message);
    std::printf("pace-replay: %s: captured on %s (%s), %ux%u, %zu resources, %zu commands, %llu draws\n", dir.c_str(),
                capture->backend.c_str(), capture->device.c_str(), capture->width, capture->height,
                capture->resources.size(), capture->stream.command_count(),
                static_cast<unsigned long long>(capture->stream.counts().draws));
    const std::filesystem::path reference_path = std::filesystem::path(dir) / "frame.png";
    std::optional<image_rgba8> reference;
    if (std::error_code ec; std::filesystem::exists(reference_path, ec)) {
        auto img = read_png(reference_path);
        if (!img) return failed(img.err().message);
        reference = std::move(*img);
    }

    int code = 0;
    for (const std::string& name : names) {
        auto b = make_backend(name, {.width = capture->width, .height = capture->height, .context = context,
                                     .device = device, .validate = true, .gpu_timers = false});
        // A context or device the backend does not know is the command line's mistake.
        if (!b) return b.err().code == log_code::invalid_argument ? bad(name + ": " + b.err().message) : failed(name + ": " + b.err().message);
        auto r = capture::replayer::create(**b, *capture);
        if (!r) return failed(name + ": " + r.err().message);
        std::vector<double> ms;
        status outcome;  // the first error met, if any
        for (std::uint32_t f = 0; f < frames; ++f) {
            const auto start = std::chrono::steady_clock::now();
            status s = (*r)->frame();
            if (status fin = (*b)->finish(); s && !fin) s = fin;
            ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
            if (!s && outcome) outcome = s;
        }
        std::sort(ms.begin(), ms.end());
        const backend_counters counters = (*b)->counters();
        std::printf("  %-5s median %9.3f ms over %u frame%s  %llu draws a frame  errors %llu  %s\n", name.c_str(),
                    ms[ms.size() / 2], frames, frames == 1 ? "" : "s",
                    static_cast<unsigned long long>(counters.draws / std::max<std::uint64_t>(1, counters.frames)),
                    static_cast<unsigned long long>(counters.errors), (*b)->device().name.c_str());
        if (!outcome) {
            std::fprintf(stderr, "pace-replay: %s: %s\n", name.c_str(), outcome.err().message.c_str());
            code = 1;
        } else if (counters.errors) {
            code = 1;
        }
        if (name == "null") continue;  // it draws nothing
        auto pixels = (*b)->read_pixels({});
        if (!pixels) return failed(name + ": reading the frame back: " + pixels.err().message);
        if (reference) {
            auto d = compare::diff(*pixels, *reference, compare::tolerance::exact());
            if (!d) std::printf("        against %s: %s\n", reference_path.c_str(), d.err().message.c_str());
            else std::printf("        against the captured image: %s\n", compare::summary(*d).c_str());
        }
        if (!out.empty()) {
            const std::string path = out_path(out, name, names.size() > 1);
            if (status s = write_png(*pixels, path); !s) return failed(s.err().message);
            std::printf("        image %s\n", path.c_str());
        }
    }
    return code;
}
