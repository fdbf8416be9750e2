// pace-compare: compares two PNG images the way the conformance suite does.
//   exit 0: equal within the tolerance; 1: they differ; 2: bad input.
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

#include "pace/compare/image_diff.hpp"

namespace {

constexpr const char* usage_text =
    "usage: pace-compare A.png B.png [options]\n"
    "\n"
    "Compares image A (actual) with image B (expected) and prints the differences.\n"
    "\n"
    "  --tolerance N         a pixel differs when a channel differs by more than N (0..255; default 0)\n"
    "  --max-fraction F      the images are equal when at most F of the pixels differ (default 0)\n"
    "  --shift S             excuse a difference the other image holds within S pixels (0 or 1;\n"
    "                        default 0): a fill-rule tie on a shared edge\n"
    "  --max-shifted F       at most F of the pixels may be excused by --shift (default 0.0001)\n"
    "  --diff OUT.png        write |A - B| amplified 16x, and a red/green error mask to OUT-mask.png\n"
    "  --mask OUT.png        write the error mask here instead\n"
    "  --json                print the figures as JSON\n"
    "  --any-format          read TGA, BMP, JPEG and the other formats stb_image knows, not just PNG\n"
    "  --help                this text\n"
    "\n"
    "Images are at most 16384 pixels a side and 64 Mpixels.\n"
    "\n"
    "exit status: 0 equal within the tolerance, 1 different, 2 bad input\n";

int bad(const std::string& message) {
    std::fprintf(stderr, "pace-compare: %s\n", message.c_str());
    return 2;
}

template <class T>
bool parse_number(std::string_view s, T& out) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc{} && end == s.data() + s.size();
}

}  // namespace

int main(int argc, char** argv) {
    using namespace pace;
    std::vector<std::string> files;
    compare::tolerance t;
    std::string diff_path, mask_path;
    bool json = false;
    image_read_options formats;
    for (int i = 1; i < argc; ++i) {
        const std::string_view a = argv[i];
        auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
        if (a == "--help" || a == "-h") {
            std::fputs(usage_text, stdout);
            return 0;
        } else if (a == "--json") {
            json = true;
        } else if (a == "--any-format") {
            formats.any_format = true;
        } else if (a == "--tolerance" || a == "--max-fraction" || a == "--shift" || a == "--max-shifted" ||
                   a == "--diff" || a == "--mask") {
            const char* v = value();
            if (!v) return bad("flag '" + std::string(a) + "' needs a value");
            const std::string_view sv = v;
            if (a == "--tolerance") {
                if (!parse_number(sv, t.channel) || t.channel < 0 || t.channel > 255)
                    return bad("flag '--tolerance' expects an integer 0..255, got '" + std::string(sv) + "'");
            } else if (a == "--shift") {
                if (!parse_number(sv, t.shift) || t.shift < 0 || t.shift > 1)
                    return bad("flag '--shift' expects 0 or 1, got '" + std::string(sv) + "'");
            } else if (a == "--max-fraction" || a == "--max-shifted") {
                double f = 0;
                if (!parse_number(sv, f) || !(f >= 0.0 && f <= 1.0))  // NaN is no fraction
                    return bad("flag '" + std::string(a) + "' expects a fraction 0..1, got '" + std::string(sv) + "'");
                (a == "--max-fraction" ? t.max_fraction : t.max_shifted_fraction) = f;
            } else {
                (a == "--diff" ? diff_path : mask_path) = v;
            }
        } else if (a.starts_with("-")) {
            return bad("unknown flag '" + std::string(a) + "' (see --help)");
        } else {
            files.emplace_back(a);
        }
    }
    if (files.size() != 2) {
        std::fputs(usage_text, stderr);
        return bad("expects two images, got " + std::to_string(files.size()));
    }
    auto actual = read_png(files[0], formats);
    if (!actual) return bad(actual.err().message);
    auto expected = read_png(files[1], formats);
    if (!expected) return bad(expected.err().message);
    auto s = compare::diff(*actual, *expected, t);
    if (!s) return bad(files[0] + " against " + files[1] + ": " + s.err().message);

    if (!diff_path.empty() && mask_path.empty()) {
        const std::filesystem::path p(diff_path);
        mask_path = (p.parent_path() / (p.stem().string() + "-mask" + p.extension().string())).string();
    }
    if (!diff_path.empty())
        if (status st = write_png(compare::difference_image(*actual, *expected), diff_path); !st)
            return bad(st.err().message);
    if (!mask_path.empty())
        if (status st = write_png(compare::error_mask(*actual, *expected, t), mask_path); !st)
            return bad(st.err().message);

    if (json) {
        std::printf("%s\n", compare::to_json(*s, t).c_str());
    } else {
        std::printf("%s against %s: %s\n", files[0].c_str(), files[1].c_str(), compare::summary(*s).c_str());
        std::printf("histogram of max |d| per pixel:");
        int lower = 0;
        for (std::size_t b = 0; b < s->histogram.size(); ++b) {
            if (s->histogram[b]) {
                if (lower == compare::histogram_upper[b])
                    std::printf(" %d: %llu", lower, (unsigned long long)s->histogram[b]);
                else
                    std::printf(" %d-%d: %llu", lower, compare::histogram_upper[b], (unsigned long long)s->histogram[b]);
            }
            lower = compare::histogram_upper[b] + 1;
        }
        std::printf("\n");
        if (!diff_path.empty()) std::printf("difference image %s, error mask %s\n", diff_path.c_str(), mask_path.c_str());
    }
    return s->within ? 0 : 1;
}
