// pace-results: docs/results.md from the files `./pace.sh results` and the bench/ scripts write
// into docs/results/. Every table is written from a file, never typed by hand, and stamped with
// the commit and machine that file was measured on (docs/results/stamps.tsv), so no figure in
// the docs can go stale without saying so.
//   pace-results RESULTS_DIR OUT.md
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct stamp {
    std::string commit, machine, date, how;
};

// file \t commit \t machine \t date \t how ("measured": written by the run at that commit;
// "committed": a file older than the stamps, named by the commit that last changed it).
std::map<std::string, stamp> read_stamps(const fs::path& dir) {
    std::map<std::string, stamp> out;
    std::ifstream in(dir / "stamps.tsv");
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::stringstream ss(line);
        for (std::string x; std::getline(ss, x, '\t');) f.push_back(x);
        if (f.size() >= 5 && f[0] != "file") out[f[0]] = {f[1], f[2], f[3], f[4]};
    }
    return out;
}

std::string fixed(double v, int digits) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

std::string thousands(double v) {
    std::string s = fixed(v, 0), out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (i > 0 && (s.size() - i) % 3 == 0 && s[i - 1] != '-') out.push_back(',');
        out.push_back(s[i]);
    }
    return out;
}

std::optional<json> read_json(const fs::path& p) {
    std::ifstream in(p);
    if (!in) return std::nullopt;
    json j = json::parse(in, nullptr, false);
    if (j.is_discarded()) return std::nullopt;
    return j;
}

// A CSV's rows, quoted fields kept whole.
std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
    std::vector<std::vector<std::string>> rows;
    std::ifstream in(p);
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> row;
        std::string cell;
        bool quoted = false;
        for (char c : line) {
            if (c == '"') quoted = !quoted;
            else if (c == ',' && !quoted) row.push_back(std::exchange(cell, {}));
            else cell.push_back(c);
        }
        row.push_back(cell);
        rows.push_back(std::move(row));
    }
    return rows;
}

class writer {
public:
    writer(fs::path dir, std::map<std::string, stamp> stamps) : dir_(std::move(dir)), stamps_(std::move(stamps)) {}

    std::ostringstream out;
    std::vector<std::string> missing;

    void stamp_of(const std::vector<std::string>& files) {
        std::map<std::string, std::vector<std::string>> by;  // one line per distinct stamp
        for (const std::string& f : files) {
            const auto it = stamps_.find(f);
            const std::string key = it == stamps_.end() ? "no stamp"
                                    : it->second.how == "measured"
                                        ? "measured at " + it->second.commit + " on " + it->second.machine + ", " + it->second.date
                                        : "written before stamps were kept; last committed at " + it->second.commit + " (" +
                                              it->second.date + "), on " + it->second.machine;
            by[key].push_back("`" + f + "`");
        }
        for (const auto& [text, names] : by) {
            std::string list;
            for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
            out << "<sub>" << list << ": " << text << "</sub>\n\n";
        }
    }

    bool has(const std::string& f) const { return fs::exists(dir_ / f); }
    bool exists(const std::string& f) {
        if (fs::exists(dir_ / f)) return true;
        missing.push_back(f);
        return false;
    }
    std::optional<json> report(const std::string& f) { return exists(f) ? read_json(dir_ / f) : std::nullopt; }
    std::vector<std::vector<std::string>> csv(const std::string& f) {
        return exists(f) ? read_csv(dir_ / f) : std::vector<std::vector<std::string>>{};
    }
    // The Markdown table rows of a file a tool printed (its lines that start with '|').
    std::vector<std::string> table_lines(const std::string& f) {
        std::vector<std::string> lines;
        if (!exists(f)) return lines;
        std::ifstream in(dir_ / f);
        for (std::string line; std::getline(in, line);)
            if (line.rfind('|', 0) == 0) lines.push_back(line);
        return lines;
    }

private:
    fs::path dir_;
    std::map<std::string, stamp> stamps_;
};

double median_ms(const json& j) { return j.value("frame_ms", json::object()).value("median", 0.0); }

void default_scene(writer& w) {
    w.out << "## The Pacemark scene\n\n`pacemark --backend B --frames 50 --warmup 5` (8,000 instances, 1280x720):\n\n"
             "| backend | visible | draws | frame (median) | instances/s | bottleneck |\n|---|---|---|---|---|---|\n";
    std::vector<std::string> files;
    for (const char* b : {"gl", "vk"}) {
        const std::string f = std::string("default-") + b + ".json";
        const auto j = w.report(f);
        if (!j) continue;
        files.push_back(f);
        w.out << "| " << b << " | " << thousands(j->value("visible_instances", 0.0)) << " | " << j->value("draw_calls", 0) << " | "
              << fixed(median_ms(*j), 2) << " ms | " << thousands(j->value("instances_per_s", 0.0)) << " | "
              << j->value("bottleneck", std::string()) << " |\n";
    }
    w.out << "\n";
    w.stamp_of(files);
}

void compare(writer& w) {
    w.out << "## Against the hand-written loops\n\n`pacemark --backend B --compare [--size 320x180] --frames 50 --warmup 5`: "
             "Pace, the ideal loop (one instanced draw per batch, written by hand) and the naive loop (one draw per job), "
             "interleaved frame by frame, each timed to completion. Aims: pace/ideal instances/s at least 0.9; "
             "naive/pace frame time at least 4.\n\n"
             "| backend, size | pace | ideal | naive | pace/ideal | naive/pace | pixels differing (ideal, naive) |\n"
             "|---|---|---|---|---|---|---|\n";
    std::vector<std::string> files;
    for (const char* f : {"compare-gl.json", "compare-vk.json", "compare-gl-320x180.json", "compare-vk-320x180.json"}) {
        const auto j = w.report(f);
        if (!j || !j->contains("compare")) continue;
        files.push_back(f);
        const json& c = (*j)["compare"];
        const json size = j->value("size", json::object());
        const double pi = c.value("pace_vs_ideal", 0.0), np = c.value("naive_vs_pace", 0.0);
        const json px = c.value("pixels_differing", json::object());
        w.out << "| " << j->value("backend", std::string()) << ", " << size.value("width", 0) << "x" << size.value("height", 0) << " | "
              << fixed(median_ms(c["pace"]), 2) << " ms | " << fixed(median_ms(c["ideal"]), 2) << " ms | "
              << fixed(median_ms(c["naive"]), 2) << " ms | " << fixed(pi, 2) << (pi >= 0.9 ? " (met)" : " (missed)") << " | "
              << fixed(np, 2) << (np >= 4.0 ? " (met)" : " (missed)") << " | " << px.value("ideal", -1) << ", "
              << px.value("naive", -1) << " |\n";
    }
    w.out << "\n";
    w.stamp_of(files);
}

// A sweep CSV (pacemark --sweep): the columns a reader compares.
void sweep(writer& w, const std::string& title, const std::string& command, const std::vector<std::string>& files,
           const std::string& key) {
    w.out << "## " << title << "\n\n" << command << "\n\n| backend | " << key
          << " | visible | frame (median) | p95 | instances/s | bottleneck |\n|---|---|---|---|---|---|---|\n";
    std::vector<std::string> used;
    for (const std::string& f : files) {
        const auto rows = w.csv(f);
        if (rows.size() < 2) continue;
        used.push_back(f);
        const auto& h = rows[0];
        auto col = [&](const char* name) { return std::size_t(std::find(h.begin(), h.end(), name) - h.begin()); };
        const std::string backend = f.substr(f.find('-') + 1, f.find('.') - f.find('-') - 1);
        for (std::size_t r = 1; r < rows.size(); ++r) {
            const auto& row = rows[r];
            auto at = [&](const char* name) { const std::size_t c = col(name); return c < row.size() ? row[c] : std::string(); };
            auto num = [&](const char* name) { const std::string s = at(name); return s.empty() ? 0.0 : std::stod(s); };
            w.out << "| " << backend << " | " << thousands(num(key.c_str())) << " | " << thousands(num("visible_instances")) << " | "
                  << fixed(num("frame_ms_median"), 2) << " ms | " << fixed(num("frame_ms_p95"), 2) << " ms | "
                  << thousands(num("instances_per_s")) << " | " << at("bottleneck") << " |\n";
        }
    }
    w.out << "\n";
    for (const std::string& f : used)
        if (const std::string svg = f.substr(0, f.size() - 4) + ".svg"; w.has(svg))
            w.out << "![" << svg << "](results/" << svg << ")\n";
    w.out << "\n";
    w.stamp_of(used);
}

void crowd(writer& w) {
    w.out << "## The walking crowd\n\n`bench/crowd.sh docs/results`: `pacemark --scene crowd --backend B --instances N "
             "[--lod off]`, medians.\n\n| backend | agents | LOD | visible | draws | frame (median) | Pace's CPU stages "
             "(cull + key + sort + encode) |\n|---|---|---|---|---|---|---|\n";
    std::vector<std::string> used;
    for (const char* b : {"null", "gl", "vk"})
        for (const char* n : {"10000", "100000", "1000000"})
            for (const char* lod : {"", "-lodoff"}) {
                const std::string f = std::string("crowd-") + b + "-" + n + lod + ".json";
                if (!w.has(f)) continue;
                const auto j = w.report(f);
                if (!j) continue;
                used.push_back(f);
                const json st = j->value("stages_ms", json::object());
                double own = 0.0;
                for (const char* s : {"cull", "key", "sort", "encode"}) {
                    const json& v = st.contains(s) ? st[s] : json();
                    own += v.is_number() ? v.get<double>() : v.is_object() ? v.value("median", 0.0) : 0.0;
                }
                w.out << "| " << b << " | " << thousands(j->value("instances", 0.0)) << " | " << (*lod ? "off" : "on") << " | "
                      << thousands(j->value("visible_instances", 0.0)) << " | " << j->value("draw_calls", 0) << " | "
                      << fixed(median_ms(*j), 2) << " ms | " << fixed(own, 2) << " ms |\n";
            }
    w.out << "\n";
    w.stamp_of(used);
}

// Any other CSV of the folder, whole.
void table(writer& w, const std::string& title, const std::string& command, const std::string& f) {
    const auto rows = w.csv(f);
    if (rows.size() < 2) return;
    w.out << "## " << title << "\n\n" << command << "\n\n";
    for (std::size_t r = 0; r < rows.size(); ++r) {
        w.out << "|";
        for (const std::string& c : rows[r]) w.out << " " << c << " |";
        w.out << "\n";
        if (r == 0) {
            w.out << "|";
            for (std::size_t i = 0; i < rows[0].size(); ++i) w.out << "---|";
            w.out << "\n";
        }
    }
    w.out << "\n";
    w.stamp_of({f});
}

// A Markdown table a tool printed, whole, and a picture after it when there is one.
void markdown(writer& w, const std::string& title, const std::string& command, const std::string& f,
              const std::string& picture = {}) {
    const auto lines = w.table_lines(f);
    if (lines.empty()) return;
    w.out << "## " << title << "\n\n" << command << "\n\n";
    for (const std::string& l : lines) w.out << l << "\n";
    w.out << "\n";
    if (!picture.empty()) w.out << picture << "\n\n";
    w.stamp_of({f});
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3 || std::string(argv[1]) == "--help") {
        std::fprintf(argc == 2 ? stdout : stderr, "usage: pace-results RESULTS_DIR OUT.md\n"
                     "  writes OUT.md from the reports and CSVs in RESULTS_DIR (./pace.sh results runs it)\n");
        return argc == 2 ? 0 : 2;
    }
    const fs::path dir = argv[1];
    if (!fs::is_directory(dir)) {
        std::fprintf(stderr, "pace-results: %s: not a folder\n", argv[1]);
        return 1;
    }
    writer w(dir, read_stamps(dir));
    w.out << "# Results\n\nWritten by `./pace.sh results` (`build/bin/pace-results docs/results docs/results.md`) from the "
             "files in `docs/results/`; do not edit by hand. Under each table: the commit and machine its file was "
             "measured on. Medians throughout; GL is llvmpipe and Vulkan lavapipe unless a device says otherwise.\n\n";
    default_scene(w);
    compare(w);
    sweep(w, "Instances per second as the crowd grows (thesis figure 5.1)",
          "`pacemark --backend B --sweep instances=1000,8000,64000,512000,1000000 --frames 20 --warmup 2`",
          {"sweep-gl.csv", "sweep-vk.csv"}, "instances");
    sweep(w, "The CPU pipeline at 1,000,000 instances, one and two threads",
          "`pacemark --backend B --instances 1000000 --sweep threads=1,2 --frames 20 --warmup 3`",
          {"threads-null.csv", "threads-gl.csv", "threads-vk.csv"}, "threads");
    crowd(w);
    table(w, "The crowd's update", "`bench/crowd.sh docs/results`: the application's update stage, moving and standing.",
          "crowd-update.csv");
    table(w, "The walking crowd against the memory bound",
          "`bench/crowd.sh docs/results bound`: 1,000,000 agents on null, five interleaved runs of `pacemark --scene crowd "
          "--backend null --instances 1000000 --threads T --frames 20 --warmup 8` for each thread count, beside "
          "`pace-microbench --benchmark_filter=bm_bandwidth` in the same run. The bytes are what each stage reads and "
          "writes (the script lists them); the bound is their time at the copy bandwidth; \"x bound\" is one thread's "
          "time over it.",
          "crowd-bound.csv");
    table(w, "Animation on the CPU path", "`bench/animation.sh docs/results` on null.", "animation-cpu.csv");
    table(w, "Animation on the GPU", "`bench/animation.sh docs/results` on gl.", "animation-gpu.csv");
    table(w, "Skinning's own cost", "`bench/animation.sh docs/results`: a crowd of the 10,000 full-resolution figures.",
          "animation-skinning.csv");
    table(w, "GL and Vulkan agree", "`bench/agreement.sh docs/results`: `pacemark --backend gl,gl:zink,vk SCENE --instances N "
          "--size WxH --frames 1 --warmup 0`, the pixels of gl:zink's and vk's images that differ from gl's (llvmpipe).",
          "agreement.csv");
    markdown(w, "Conformance", "`bench/agreement.sh docs/results`: `pace-conformance --markdown --sheet docs/conformance.png`; "
             "\"max\" is the largest channel difference in 0..255.", "conformance.md",
             "![Every conformance scene's reference image, in table order](conformance.png)");
    table(w, "GPU and occlusion culling", "`bench/occlusion.sh docs/results`.", "occlusion.csv");
    table(w, "Several devices in one process", "`bench/devices.sh docs/results`.", "devices.csv");
    table(w, "Several processes (MPI), the Pacemark grid", "`bench/distributed.sh docs/results`.", "distributed.csv");
    table(w, "Several processes (MPI), the crowd", "`bench/distributed.sh docs/results`.", "distributed-crowd.csv");
    std::ofstream out(argv[2]);
    out << w.out.str();
    if (!out) {
        std::fprintf(stderr, "pace-results: cannot write %s\n", argv[2]);
        return 1;
    }
    std::sort(w.missing.begin(), w.missing.end());
    w.missing.erase(std::unique(w.missing.begin(), w.missing.end()), w.missing.end());
    for (const std::string& m : w.missing)
        std::fprintf(stderr, "pace-results: %s/%s is missing; its table is left out\n", argv[1], m.c_str());
    std::printf("pace-results: %s written\n", argv[2]);
    return 0;
}
