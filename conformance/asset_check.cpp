#include "asset_check.hpp"

#include <cstdio>
#include <cstring>
#include <fstream>

#include "pace/scenes/asset_view.hpp"
#include "suite.hpp"

namespace pace::conformance {

namespace {

// Text for HTML: the five characters it reserves escaped.
std::string escaped(std::string_view s) {
    std::string out;
    for (char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&#39;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string percent(double f) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f%%", 100.0 * f);
    return buf;
}

}  // namespace

result<asset_report> check_asset(const std::filesystem::path& file, const std::vector<test::backend_case>& cases,
                                 const asset_check_options& options) {
    asset_report report{.file = file.string(), .options = options};
    if (cases.empty()) return make_error(log_code::invalid_argument, "no backend to draw " + file.string() + " on");
    if (options.frames > 64) return make_error(log_code::invalid_argument, std::to_string(options.frames) + " frames (1 to 64)");
    // The file is read once, before any backend: a file that cannot be read is the error.
    auto model = read_asset(file);
    if (!model) return model.err();
    if (!options.clip.empty() && !model->find_clip(options.clip)) {
        std::string clips;
        for (const animation_clip& c : model->clips) clips += (clips.empty() ? "" : ", ") + c.name;
        return make_error(log_code::invalid_argument, file.string() + ": no clip named '" + options.clip + "' (its clips: " +
                                                          (clips.empty() ? "none" : clips) + ")");
    }
    const std::string name = file.filename().string();
    // A model that plays a clip shows four poses by default, a still one its one frame.
    if (report.options.frames == 0) report.options.frames = model->skeleton.joint_count() > 0 && !model->clips.empty() ? 4 : 1;
    const std::uint32_t frames = report.options.frames;
    for (const test::backend_case& which : cases) {
        asset_case out{.which = which};
        const problem_log log(out.problems);
        auto made = make_validated(which, options.width, options.height);
        if (!made) {
            out.problems.push_back(made.err().message);
            report.cases.push_back(std::move(out));
            continue;
        }
        std::unique_ptr<backend> b = std::move(*made);
        out.device = b->device().name;
        {
            auto view = asset_view::create(*b, *model, name, {.width = options.width, .height = options.height, .clip = options.clip});
            if (!view) {
                out.problems.push_back(view.err().message);
            } else {
                if (report.times.empty()) {
                    report.summary = (*view)->summary();
                    for (std::uint32_t f = 0; f < frames; ++f) report.times.push_back((*view)->clip_seconds() * float(f) / float(frames));
                }
                for (float t : report.times) {
                    auto image = (*view)->draw(t);
                    if (!image) {
                        out.problems.push_back(image.err().message);
                        out.frames.clear();
                        break;
                    }
                    out.frames.push_back(std::move(*image));
                }
            }
        }
        if (status st = b->finish(); !st) out.problems.push_back(st.err().message);
        note_counters(*b, out.problems);
        report.cases.push_back(std::move(out));
    }
    // Every backend against the first, frame by frame, to the bit.
    const asset_case& reference = report.cases.front();
    for (asset_case& c : report.cases) {
        const std::string name = c.which.label();
        for (const std::string& p : c.problems) report.failures.push_back(name + ": " + p);
        if (c.frames.size() != report.times.size()) {
            report.failures.push_back(name + ": drew " + std::to_string(c.frames.size()) + " of " + std::to_string(report.times.size()) + " frames");
            continue;
        }
        if (&c == &reference) continue;
        for (std::size_t f = 0; f < c.frames.size() && f < reference.frames.size(); ++f) {
            auto d = compare::diff(c.frames[f], reference.frames[f], compare::tolerance::exact());
            if (!d) {
                report.failures.push_back(name + ": " + d.err().message);
                c.vs_reference.emplace_back();
                continue;
            }
            if (d->differing)
                report.failures.push_back(name + " frame " + std::to_string(f) + ": " + std::to_string(d->differing) + " pixels differ from " +
                                          reference.which.label() + "'s (" + percent(double(d->differing) / double(d->pixels())) + ")");
            c.vs_reference.push_back(*d);
        }
    }
    // The model must be in the frame: a file drawn as nothing passes no check.
    if (!reference.frames.empty()) {
        const image_rgba8& first = reference.frames.front();
        const std::uint8_t* clear = first.pixels.data();
        std::uint64_t covered = 0;
        for (std::size_t i = 0; i < first.pixels.size(); i += 4) covered += std::memcmp(first.pixels.data() + i, clear, 4) != 0;
        // The corner is the clear colour (the view frames the model inside the frame).
        report.coverage = double(covered) / double(first.pixels.size() / 4);
        if (covered == 0) report.failures.push_back(reference.which.label() + ": the frame is the clear colour alone: nothing was drawn");
    }
    return report;
}

status write_asset_report(const asset_report& report, const std::filesystem::path& html) {
    const std::filesystem::path folder = html.parent_path().empty() ? std::filesystem::path(".") : html.parent_path();
    const std::string files = html.stem().string() + "_files";
    std::error_code ec;
    std::filesystem::create_directories(folder / files, ec);
    if (ec) return make_error(log_code::io_error, (folder / files).string() + ": " + ec.message());
    std::string body;
    auto picture = [&](const image_rgba8& image, const std::string& name, const std::string& alt) -> status {
        if (status st = write_png(image, folder / files / name); !st) return st;
        // Shown at most 320 wide; a click opens the full size.
        const std::string src = escaped(files + "/" + name);
        body += "<figure><a href=\"" + src + "\"><img src=\"" + src + "\" alt=\"" + escaped(alt) + "\" width=\"" +
                std::to_string(image.width) + "\" height=\"" + std::to_string(image.height) + "\"></a><figcaption>" + escaped(alt) +
                "</figcaption></figure>\n";
        return {};
    };
    const bool pass = report.passed();
    body += "<h1>" + escaped(std::filesystem::path(report.file).filename().string()) + "</h1>\n";
    body += "<p class=\"summary\">" + escaped(report.file) + ": " + escaped(report.summary) + "; " +
            std::to_string(report.options.width) + "x" + std::to_string(report.options.height) + ", " +
            std::to_string(report.times.size()) + " frame" + (report.times.size() == 1 ? "" : "s") + ", the model covers " +
            percent(report.coverage) + " of the first</p>\n";
    body += std::string("<p id=\"verdict\" class=\"") + (pass ? "pass" : "fail") + "\">" +
            (pass ? "PASS: every backend drew every frame to the bit, validation-clean" : "FAIL") + "</p>\n";
    if (!pass) {
        body += "<ul class=\"failures\">\n";
        for (const std::string& f : report.failures) body += "<li>" + escaped(f) + "</li>\n";
        body += "</ul>\n";
    }
    body += "<table><tr><th>backend</th><th>device</th><th>against " + escaped(report.cases.front().which.label()) + "</th></tr>\n";
    for (const asset_case& c : report.cases) {
        std::string against = &c == &report.cases.front() ? "reference" : "";
        std::uint64_t differing = 0;
        for (const auto& d : c.vs_reference) differing += d ? d->differing : 0;
        if (against.empty()) against = c.frames.empty() ? "did not draw" : differing == 0 ? "equal to the bit" : std::to_string(differing) + " pixels differ";
        body += "<tr><td>" + escaped(c.which.label()) + "</td><td>" + escaped(c.device) + "</td><td>" + escaped(against) + "</td></tr>\n";
    }
    body += "</table>\n";
    for (std::size_t f = 0; f < report.times.size(); ++f) {
        char when[64];
        std::snprintf(when, sizeof when, "frame %zu: %.3f s into the clip", f, double(report.times[f]));
        body += "<h2>" + std::string(when) + "</h2>\n<div class=\"row\">\n";
        for (std::size_t ci = 0; ci < report.cases.size(); ++ci) {
            const asset_case& c = report.cases[ci];
            if (f >= c.frames.size()) continue;
            const std::string stem = "frame" + std::to_string(f) + "_" + c.which.label();
            if (status st = picture(c.frames[f], stem + ".png", c.which.label()); !st) return st;
            if (ci > 0 && f < c.vs_reference.size() && c.vs_reference[f] && c.vs_reference[f]->differing) {
                const image_rgba8 heat = compare::difference_image(c.frames[f], report.cases.front().frames[f], 32);
                if (status st = picture(heat, stem + "_heat.png",
                                        c.which.label() + " against " + report.cases.front().which.label() + ": |difference| x 32 (" +
                                            std::to_string(c.vs_reference[f]->differing) + " pixels)");
                    !st)
                    return st;
            }
        }
        body += "</div>\n";
    }
    const std::string page = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>Pace conformance: " +
                             escaped(std::filesystem::path(report.file).filename().string()) +
                             "</title>\n<style>body{font-family:sans-serif;margin:1.5em;background:#fafafa;color:#222}"
                             ".row{display:flex;flex-wrap:wrap;gap:0.8em}figure{margin:0}figcaption{font-size:0.85em}"
                             "img{width:min(320px,100%);height:auto;image-rendering:pixelated;border:1px solid #ccc}"
                             ".pass{color:#06702a;font-weight:bold}.fail{color:#b00020;font-weight:bold}"
                             "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:0.2em 0.6em;text-align:left}</style>\n"
                             // The pictures that loaded, counted for headless checks of the page.
                             "<script>window.addEventListener('load',()=>{const i=[...document.images];"
                             "document.body.dataset.images=i.length;"
                             "document.body.dataset.loaded=i.filter(x=>x.complete&&x.naturalWidth>0).length;});</script>\n"
                             "</head><body>\n" +
                             body + "</body></html>\n";
    std::ofstream out(html, std::ios::binary);
    out << page;
    if (!out) return make_error(log_code::io_error, html.string() + ": could not be written");
    return {};
}

}  // namespace pace::conformance
