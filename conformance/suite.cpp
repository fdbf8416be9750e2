#include "suite.hpp"

#include <cctype>
#include <cstring>
#include <map>

#include "pace/device/backend_registry.hpp"

#ifndef PACE_GOLDEN_DIR
#error "PACE_GOLDEN_DIR must name tests/golden"
#endif
#ifndef PACE_CONFORMANCE_OUT_DIR
#error "PACE_CONFORMANCE_OUT_DIR must name the build's test output folder"
#endif

namespace pace::conformance {

namespace {

// "llvmpipe (LLVM 15.0.6, 256 bits)" -> "llvmpipe": the part of a device name fit for a file name.
std::string short_device_name(const std::string& name) {
    std::string out;
    for (char c : name) {
        if (c == ' ' || c == '(') break;
        out += std::isalnum(static_cast<unsigned char>(c)) ? char(std::tolower(static_cast<unsigned char>(c))) : '_';
    }
    return out.empty() ? "device" : out;
}

bool identical(const image_rgba8& a, const image_rgba8& b) {
    return a.width == b.width && a.height == b.height && a.pixels == b.pixels;
}

}  // namespace

std::filesystem::path default_golden_dir() { return PACE_GOLDEN_DIR; }
std::filesystem::path default_output_dir() { return PACE_CONFORMANCE_OUT_DIR; }

problem_log::problem_log(std::vector<std::string>& into) {
    set_logger([&into](log_level level, log_code, std::string_view message) {
        // Warnings are kept too: a validation warning fails the check, and says why.
        if (level == log_level::error || level == log_level::warning) into.emplace_back(message);
    });
}
problem_log::~problem_log() { set_logger({}); }

result<std::unique_ptr<backend>> make_validated(const backend_case& which, std::uint32_t width, std::uint32_t height) {
    test::register_backends();
    return make_backend(which.backend, {.width = width, .height = height, .context = which.context, .validation = true, .validate = true});
}

void note_counters(backend& b, std::vector<std::string>& problems) {
    const backend_counters c = b.counters();
    if (c.errors) problems.push_back(std::to_string(c.errors) + " backend errors counted");
    if (c.warnings) problems.push_back(std::to_string(c.warnings) + " validation warnings counted");
}

result<rendering> render(const conformance_scene& scene, const backend_case& which, culling_mode culling, bool occlusion) {
    rendering out{.which = which};
    const problem_log log(out.problems);
    auto made = make_validated(which, scene.width, scene.height);
    if (!made) return made.err();
    std::unique_ptr<backend> b = std::move(*made);
    out.device = short_device_name(b->device().name);
    {
        scene_kit kit(*b, scene.width, scene.height);
        kit.set_culling(culling);
        kit.set_occlusion(occlusion);
        auto image = scene.draw(kit);
        out.gpu_sets = kit.gpu_sets();
        out.through_renderer = kit.through_renderer();
        out.occluded = kit.occluded();
        if (!image) return make_error(image.err().code, scene.name + " on " + which.label() + ": " + image.err().message);
        out.image = std::move(*image);
    }
    if (status st = b->finish(); !st) return st.err();
    note_counters(*b, out.problems);
    return out;
}

compare::tolerance rules(const conformance_scene& scene) {
    compare::tolerance t = scene.kind == scene_kind::flat ? compare::tolerance::exact() : compare::tolerance::shaded();
    if (!scene.edge_rule.empty()) t.shift = 1;
    return t;
}

std::vector<std::string> check_probes(const conformance_scene& scene, const image_rgba8& image) {
    std::vector<std::string> failures;
    for (const probe& p : scene.probes) {
        if (p.x >= image.width || p.y >= image.height) {
            failures.push_back("probe (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ") lies outside the " +
                               std::to_string(image.width) + "x" + std::to_string(image.height) + " image");
            continue;
        }
        const rgba8 a = image.at(p.x, p.y), e = p.expected;
        const int d = std::max({std::abs(a.r - e.r), std::abs(a.g - e.g), std::abs(a.b - e.b), std::abs(a.a - e.a)});
        if (d > p.tolerance)
            failures.push_back("pixel (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ") [" + p.what + "] is (" +
                               std::to_string(a.r) + ", " + std::to_string(a.g) + ", " + std::to_string(a.b) + ", " +
                               std::to_string(a.a) + "), expected (" + std::to_string(e.r) + ", " + std::to_string(e.g) +
                               ", " + std::to_string(e.b) + ", " + std::to_string(e.a) + ") within " +
                               std::to_string(p.tolerance));
    }
    return failures;
}

compare::tolerance backend_rules(const conformance_scene& scene) {
    compare::tolerance t = compare::tolerance::exact();
    if (!scene.edge_rule.empty()) t.shift = 1;
    return t;
}

namespace {

verdict judge_by(const compare::tolerance& t, const image_rgba8& actual, const image_rgba8& expected) {
    auto s = compare::diff(actual, expected, t);
    if (!s) return {false, s.err().message, std::nullopt};
    return {s->within, compare::summary(*s), *s};
}

}  // namespace

verdict judge(const conformance_scene& scene, const image_rgba8& actual, const image_rgba8& expected) {
    return judge_by(rules(scene), actual, expected);
}

verdict judge_backends(const conformance_scene& scene, const image_rgba8& actual, const image_rgba8& expected) {
    return judge_by(backend_rules(scene), actual, expected);
}

std::filesystem::path goldens::path_for(const conformance_scene& scene, const std::string& backend) const {
    const std::filesystem::path own = dir / (scene.name + "-" + backend + ".png");
    return std::filesystem::exists(own) ? own : dir / (scene.name + ".png");
}

result<image_rgba8> goldens::load(const conformance_scene& scene, const std::string& backend) const {
    const std::filesystem::path p = path_for(scene, backend);
    if (!std::filesystem::exists(p))
        return make_error(log_code::file_not_found,
                          "no golden image " + p.string() + " for scene '" + scene.name +
                              "'; run ./pace.sh test --update-goldens, then review and commit it");
    return read_png(p);
}

result<std::vector<std::string>> goldens::update(const conformance_scene& scene,
                                                 const std::vector<rendering>& images) const {
    if (images.empty()) return make_error(log_code::invalid_argument, scene.name + ": nothing rendered");
    std::vector<std::string> report;
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    bool all_equal = true;
    for (const rendering& r : images) all_equal = all_equal && identical(r.image, images[0].image);

    // What to write: one shared file, or the first image of each backend.
    std::map<std::filesystem::path, const rendering*> files;
    std::vector<std::filesystem::path> stale;
    if (all_equal) {
        files[dir / (scene.name + ".png")] = &images[0];
        for (const rendering& r : images) stale.push_back(dir / (scene.name + "-" + r.which.backend + ".png"));
    } else {
        for (const rendering& r : images) files.emplace(dir / (scene.name + "-" + r.which.backend + ".png"), &r);
        stale.push_back(dir / (scene.name + ".png"));
    }
    for (const auto& [path, r] : files) {
        std::string state = "new";
        if (std::filesystem::exists(path)) {
            auto old = read_png(path);
            if (old && identical(*old, r->image)) {
                report.push_back("unchanged " + path.string());
                continue;
            }
            state = "changed";
            if (old) {
                auto d = compare::diff(r->image, *old, compare::tolerance::exact());
                state += d ? " (" + compare::summary(*d) + ")" : " (" + d.err().message + ")";
            }
        }
        if (status st = write_png(r->image, path); !st) return st.err();
        report.push_back(state + " " + path.string() + " from " + r->which.label());
    }
    for (const std::filesystem::path& p : stale)
        if (!files.count(p) && std::filesystem::remove(p, ec)) report.push_back("removed " + p.string());
    return report;
}

std::vector<std::filesystem::path> write_failure_images(const std::filesystem::path& dir, const conformance_scene& scene,
                                                        const rendering& actual, const image_rgba8& expected) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    const std::string stem = scene.name + "-" + actual.which.label() + "-" + actual.device;
    std::vector<std::filesystem::path> written;
    auto save = [&](const image_rgba8& img, const std::string& suffix) {
        const std::filesystem::path p = dir / (stem + suffix);
        if (write_png(img, p)) written.push_back(p);
    };
    save(actual.image, ".actual.png");
    save(expected, ".expected.png");
    if (actual.image.width == expected.width && actual.image.height == expected.height) {
        save(compare::difference_image(actual.image, expected), ".diff.png");
        save(compare::error_mask(actual.image, expected, rules(scene)), ".mask.png");
    }
    return written;
}

}  // namespace pace::conformance
