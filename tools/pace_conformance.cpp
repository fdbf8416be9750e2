// pace-conformance: runs the conformance scenes on the headless backends and prints, per scene,
// how each backend's image compares with the reference backend, with its golden and at its
// computed pixels. --update-goldens rewrites the goldens (for review) and says which changed.
#include <algorithm>
#include <chrono>
#include <cstring>
#include <cstdio>
#include <string>
#include <vector>

#include "asset_check.hpp"
#include "split_list.hpp"
#include "suite.hpp"

namespace {

using namespace pace;
using namespace pace::conformance;

constexpr const char* usage_text =
    "usage: pace-conformance [options]\n"
    "       pace-conformance FILE.gltf|FILE.glb|FILE.obj [--backend A,B] [--frames N] [--size WxH]\n"
    "                        [--clip NAME] [--out DIR/report.html]\n"
    "\n"
    "Draws every conformance scene on every headless backend and compares the images with each\n"
    "other, with the golden images and at the scenes' computed pixels.\n"
    "\n"
    "With a FILE, draws that model as it means (its materials through the metallic-roughness\n"
    "programs, seen from the front three-quarters; a skinned model at N pose times over its clip)\n"
    "on every headless backend, validation on, and compares each backend's frames with the first's\n"
    "to the bit. --out writes an HTML report (the frames side by side, heat maps where they\n"
    "differ, the verdict) with its pictures in DIR/report_files/.\n"
    "\n"
    "  --frames N         with FILE: pose times spread over the clip (default 4 for a skinned\n"
    "                     model, 1 for a static one; up to 64)\n"
    "  --size WxH         with FILE: the frame (default 640x480)\n"
    "  --clip NAME        with FILE: the clip a skinned model plays (default its first)\n"
    "  --scene A,B        only these scenes (see --list)\n"
    "  --backend A,B      only these cases: gl_osmesa, gl_egl, gl_zink, vk (the first is the reference)\n"
    "  --list             list the scenes and what each tests\n"
    "  --goldens DIR      golden images (default: the source tree's tests/golden)\n"
    "  --out DIR          where failures write actual, expected, diff and mask images (with FILE:\n"
    "                     the HTML report's path)\n"
    "  --culling cpu|gpu  where the scenes drawn through the renderer cull their instance sets\n"
    "                     (default cpu); gpu must give the same images, so the same goldens\n"
    "  --occlusion on|off with --culling gpu, occlusion culling too in the scenes that draw with\n"
    "                     it (the Pacemark frames, crowd_buildings): again the same images\n"
    "  --update-goldens   rewrite the goldens from this run and say which changed\n"
    "  --markdown         print the results as a Markdown table\n"
    "  --sheet FILE.png   also write a contact sheet: each scene's reference image, in table order\n"
    "  --help             this text\n"
    "\n"
    "exit status: 0 every check passed, 1 a check failed, 2 bad arguments (or a FILE that cannot\n"
    "be read)\n";

// "equal", or the worst channel difference and the differing pixels.
std::string brief(const verdict& v) {
    if (!v.stats) return "error: " + v.message;
    const compare::diff_stats& s = *v.stats;
    const int worst = std::max({s.max_difference[0], s.max_difference[1], s.max_difference[2], s.max_difference[3]});
    if (worst == 0) return "equal";
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s max %d, %llu px over (%.4f%%)%s", v.ok ? "" : "FAIL", worst,
                  (unsigned long long)s.differing, 100.0 * double(s.differing) / double(s.pixels()),
                  s.excused ? (", " + std::to_string(s.excused) + " edge-excused").c_str() : "");
    std::string out = buf;
    if (!out.empty() && out[0] == ' ') out.erase(0, 1);
    return out;
}

// Each image scaled (nearest texel, aspect kept) into a cell of a grid, row by row from the top.
image_rgba8 contact_sheet(const std::vector<image_rgba8>& images) {
    constexpr std::uint32_t cell_w = 160, cell_h = 120, gap = 4, columns = 6;
    const std::uint32_t rows = std::uint32_t((images.size() + columns - 1) / columns);
    const std::uint32_t w = columns * (cell_w + gap) + gap, h = rows * (cell_h + gap) + gap;
    image_rgba8 sheet{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 4, 255)};
    for (std::size_t i = 0; i < images.size(); ++i) {
        const image_rgba8& img = images[i];
        const double scale = std::min(double(cell_w) / img.width, double(cell_h) / img.height);
        const auto sw = std::uint32_t(img.width * scale), sh = std::uint32_t(img.height * scale);
        const std::uint32_t col = std::uint32_t(i % columns), row = std::uint32_t(i / columns);
        const std::uint32_t x0 = gap + col * (cell_w + gap) + (cell_w - sw) / 2;
        // Memory row 0 is the bottom: the sheet's first row of cells goes at the top of the picture.
        const std::uint32_t y0 = h - (gap + row * (cell_h + gap) + cell_h) + (cell_h - sh) / 2;
        for (std::uint32_t y = 0; y < sh; ++y)
            for (std::uint32_t x = 0; x < sw; ++x) {
                const auto sx = std::min(img.width - 1, std::uint32_t(x / scale));
                const auto sy = std::min(img.height - 1, std::uint32_t(y / scale));
                std::memcpy(&sheet.pixels[(std::size_t(y0 + y) * w + x0 + x) * 4],
                            &img.pixels[(std::size_t(sy) * img.width + sx) * 4], 4);
            }
    }
    return sheet;
}

int bad(const std::string& m) {
    std::fprintf(stderr, "pace-conformance: %s\n", m.c_str());
    return 2;
}

// The headless cases `names` names, in their order (every one when none are named).
result<std::vector<backend_case>> named_cases(const std::vector<std::string>& names) {
    const std::vector<backend_case> all = test::headless_cases();
    std::vector<backend_case> out;
    for (const std::string& n : names) {
        auto it = std::find_if(all.begin(), all.end(), [&](const backend_case& c) { return c.label() == n; });
        if (it == all.end()) {
            std::string known;
            for (const backend_case& c : all) known += (known.empty() ? "" : ", ") + c.label();
            return make_error(log_code::invalid_argument, "unknown backend case '" + n + "'; cases: " + known);
        }
        out.push_back(*it);
    }
    return out.empty() ? all : out;
}

// pace-conformance FILE: the model on each case, the verdict on stdout, the report where asked.
int check_file(const std::string& file, const std::vector<std::string>& case_names, asset_check_options options,
               const std::filesystem::path& report_path) {
    auto named = named_cases(case_names);
    if (!named) return bad(named.err().message);
    const std::vector<backend_case>& cases = *named;
    if (!report_path.empty() && report_path.extension() != ".html")
        return bad("--out with a FILE names the report, DIR/NAME.html; got '" + report_path.string() + "'");
    std::fprintf(stderr, "pace-conformance: %s on %zu backend%s\n", file.c_str(), cases.size(), cases.size() == 1 ? "" : "s");
    auto report = check_asset(file, cases, options);
    if (!report) return bad(report.err().message);
    std::fprintf(stderr, "pace-conformance: %u frame%s\n", report->options.frames, report->options.frames == 1 ? "" : "s");
    std::printf("%s: %s\n", file.c_str(), report->summary.c_str());
    for (const asset_case& c : report->cases) {
        std::uint64_t differing = 0;
        for (const auto& d : c.vs_reference) differing += d ? d->differing : 0;
        const std::string against = &c == &report->cases.front() ? "reference"
                                    : c.frames.empty()          ? "did not draw"
                                    : differing == 0            ? "equal to the bit"
                                                                : std::to_string(differing) + " pixels differ";
        std::printf("  %-10s %-40s %s\n", c.which.label().c_str(), c.device.c_str(), against.c_str());
    }
    for (const std::string& f : report->failures) std::printf("  FAIL %s\n", f.c_str());
    if (!report_path.empty()) {
        if (status st = write_asset_report(*report, report_path); !st) return bad(st.err().message);
        std::printf("report: %s\n", report_path.string().c_str());
    }
    std::printf("conformance: %s\n", report->passed() ? "every backend drew every frame to the bit" : "FAILED (see above)");
    return report->passed() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> scene_names, case_names;
    bool list = false, update = false, markdown = false;
    culling_mode culling = culling_mode::cpu;
    bool occlusion = false;
    goldens g{default_golden_dir()};
    std::filesystem::path out_dir = default_output_dir();
    std::string sheet_path;
    std::vector<image_rgba8> sheet_images;
    std::string file, clip;
    std::uint32_t frames = 0, width = 640, height = 480;
    bool file_flags = false, out_given = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
        if (a == "--help" || a == "-h") {
            std::fputs(usage_text, stdout);
            return 0;
        } else if (a == "--list") {
            list = true;
        } else if (a == "--update-goldens") {
            update = true;
        } else if (a == "--markdown") {
            markdown = true;
        } else if (a == "--culling") {
            const char* v = value();
            if (!v || (std::string(v) != "cpu" && std::string(v) != "gpu"))
                return bad("flag '--culling' needs cpu or gpu, got '" + std::string(v ? v : "") + "'");
            culling = std::string(v) == "gpu" ? culling_mode::gpu : culling_mode::cpu;
        } else if (a == "--occlusion") {
            const char* v = value();
            if (!v || (std::string(v) != "on" && std::string(v) != "off"))
                return bad("flag '--occlusion' needs on or off, got '" + std::string(v ? v : "") + "'");
            occlusion = std::string(v) == "on";
        } else if (a == "--frames" || a == "--size" || a == "--clip") {
            const char* v = value();
            if (!v) return bad("flag '" + a + "' needs a value");
            const std::string text = v;
            if (a == "--clip") clip = text;
            if (a == "--frames") {
                char* end = nullptr;
                const long n = std::strtol(v, &end, 10);
                if (text.empty() || *end || n < 1 || n > 64) return bad("flag '--frames' needs a count from 1 to 64, got '" + text + "'");
                frames = std::uint32_t(n);
            }
            if (a == "--size") {
                unsigned w = 0, h = 0;
                char x = 0, extra = 0;
                if (std::sscanf(v, "%u%c%u%c", &w, &x, &h, &extra) != 3 || x != 'x' || w < 16 || h < 16 || w > 4096 || h > 4096)
                    return bad("flag '--size' needs WxH, 16 to 4096 a side, got '" + text + "'");
                width = w, height = h;
            }
            file_flags = true;
        } else if (a == "--scene" || a == "--backend" || a == "--goldens" || a == "--out" || a == "--sheet") {
            const char* v = value();
            if (!v) return bad("flag '" + a + "' needs a value");
            if ((a == "--scene" || a == "--backend") && split_list(v).empty())
                return bad("flag '" + a + "' needs at least one name, got '" + std::string(v) + "' (see --list)");
            if (a == "--scene") scene_names = split_list(v);
            if (a == "--backend") case_names = split_list(v);
            if (a == "--goldens") g.dir = v;
            if (a == "--out") out_dir = v, out_given = true;
            if (a == "--sheet") sheet_path = v;
        } else if (!a.empty() && a[0] != '-' && file.empty()) {
            file = a;
        } else {
            return bad("unknown argument '" + a + "' (see --help)");
        }
    }
    if (!file.empty()) {
        if (!scene_names.empty() || list || update || markdown || !sheet_path.empty() || culling != culling_mode::cpu || occlusion)
            return bad("with a FILE, only --backend, --frames, --size, --clip and --out apply");
        return check_file(file, case_names, {.width = width, .height = height, .frames = frames, .clip = clip}, out_given ? out_dir : "");
    }
    if (file_flags) return bad("--frames, --size and --clip go with a FILE (see --help)");

    if (occlusion && culling != culling_mode::gpu) return bad("--occlusion on needs --culling gpu");
    if (update && culling == culling_mode::gpu)
        return bad("--update-goldens writes the goldens of CPU culling; leave out --culling gpu");
    std::vector<const conformance_scene*> scenes;
    if (scene_names.empty())
        for (const conformance_scene& s : all_scenes()) scenes.push_back(&s);
    for (const std::string& n : scene_names) {
        const conformance_scene* s = find_scene(n);
        if (!s) {
            std::string known;
            for (const conformance_scene& k : all_scenes()) known += (known.empty() ? "" : ", ") + k.name;
            return bad("unknown scene '" + n + "'; scenes: " + known);
        }
        scenes.push_back(s);
    }
    if (list) {
        for (const conformance_scene* s : scenes)
            std::printf("%-20s %-6s %4ux%-4u %s\n", s->name.c_str(), s->kind == scene_kind::flat ? "flat" : "shaded",
                        s->width, s->height, s->what.c_str());
        return 0;
    }
    auto named = named_cases(case_names);
    if (!named) return bad(named.err().message);
    const std::vector<backend_case>& cases = *named;

    bool all_ok = true;
    std::vector<std::vector<std::string>> rows;
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t si = 0; si < scenes.size(); ++si) {
        const conformance_scene& scene = *scenes[si];
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::fprintf(stderr, "[%zu/%zu] %s (%.1f s)\n", si + 1, scenes.size(), scene.name.c_str(), elapsed);
        std::vector<rendering> images;
        std::vector<std::string> row = {scene.name, std::string(scene.kind == scene_kind::flat ? "flat, exact" : "shaded, 2/255 and 0.1%") +
                                                        (scene.edge_rule.empty() ? "" : ", 1-pixel edge shift")};
        std::string notes;
        for (const backend_case& c : cases) {
            auto r = render(scene, c, culling, occlusion && scene.occlusion);
            if (!r) {
                std::printf("%s on %s: %s\n", scene.name.c_str(), c.label().c_str(), r.err().message.c_str());
                all_ok = false;
                continue;
            }
            for (const std::string& p : r->problems) {
                std::printf("%s on %s reported: %s\n", scene.name.c_str(), c.label().c_str(), p.c_str());
                all_ok = false;
            }
            for (const std::string& f : check_probes(scene, r->image)) {
                std::printf("%s on %s: %s\n", scene.name.c_str(), c.label().c_str(), f.c_str());
                all_ok = false;
            }
            images.push_back(std::move(*r));
        }
        if (images.empty()) continue;
        sheet_images.push_back(images[0].image);
        if (update) {
            auto report = g.update(scene, images);
            if (!report) return bad(report.err().message);
            for (const std::string& line : *report) std::printf("golden %s\n", line.c_str());
            continue;
        }
        std::string vs_reference, vs_golden;
        for (std::size_t i = 0; i < images.size(); ++i) {
            const rendering& r = images[i];
            if (i > 0) {
                const verdict v = judge_backends(scene, r.image, images[0].image);
                if (!v.ok) {
                    all_ok = false;
                    std::printf("%s: %s against %s: %s\n", scene.name.c_str(), r.which.label().c_str(),
                                images[0].which.label().c_str(), v.message.c_str());
                    for (const auto& p : write_failure_images(out_dir, scene, r, images[0].image))
                        std::printf("  wrote %s\n", p.string().c_str());
                }
                vs_reference += (vs_reference.empty() ? "" : "; ") + r.which.label() + ": " + brief(v);
            }
            auto golden = g.load(scene, r.which.backend);
            if (!golden) {
                all_ok = false;
                std::printf("%s\n", golden.err().message.c_str());
                vs_golden += (vs_golden.empty() ? "" : "; ") + r.which.label() + ": missing";
                continue;
            }
            const verdict v = judge(scene, r.image, *golden);
            if (!v.ok) {
                all_ok = false;
                std::printf("%s: %s against its golden: %s\n", scene.name.c_str(), r.which.label().c_str(), v.message.c_str());
                for (const auto& p : write_failure_images(out_dir, scene, r, *golden))
                    std::printf("  wrote %s\n", p.string().c_str());
            }
            vs_golden += (vs_golden.empty() ? "" : "; ") + r.which.label() + ": " + brief(v);
        }
        row.push_back(std::to_string(scene.probes.size()));
        row.push_back(vs_reference.empty() ? "-" : vs_reference);
        row.push_back(vs_golden);
        rows.push_back(row);
    }
    if (!sheet_path.empty()) {
        if (status st = write_png(contact_sheet(sheet_images), sheet_path); !st) return bad(st.err().message);
        std::fprintf(stderr, "contact sheet %s\n", sheet_path.c_str());
    }
    if (update) return 0;

    const std::string reference = cases.front().label();
    if (markdown) {
        std::printf("| scene | rule against the golden | computed pixels | against %s, to the bit | against the golden |\n|---|---|---|---|---|\n",
                    reference.c_str());
        for (const auto& r : rows)
            std::printf("| `%s` | %s | %s | %s | %s |\n", r[0].c_str(), r[1].c_str(), r[2].c_str(), r[3].c_str(), r[4].c_str());
    } else {
        for (const auto& r : rows)
            std::printf("%-20s %-24s probes %-3s | vs %s: %s | golden: %s\n", r[0].c_str(), r[1].c_str(), r[2].c_str(),
                        reference.c_str(), r[3].c_str(), r[4].c_str());
    }
    std::printf("%s\n", all_ok ? "conformance: every check passed" : "conformance: FAILED (see above)");
    return all_ok ? 0 : 1;
}
