#include "pace/compare/image_diff.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <nlohmann/json.hpp>

namespace pace::compare {

namespace {

const std::uint8_t* px(const image_rgba8& img, std::uint32_t x, std::uint32_t y) {
    return &img.pixels[(std::size_t(y) * img.width + x) * 4];
}

int max_channel_difference(const std::uint8_t* a, const std::uint8_t* b) {
    int d = 0;
    for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(a[c]) - int(b[c])));
    return d;
}

// True when `value` appears (within `channel`) in `other` at a pixel within `shift` of (x, y).
bool found_nearby(const std::uint8_t* value, const image_rgba8& other, std::uint32_t x, std::uint32_t y, int shift,
                  int channel) {
    for (int dy = -shift; dy <= shift; ++dy)
        for (int dx = -shift; dx <= shift; ++dx) {
            const std::int64_t nx = std::int64_t(x) + dx, ny = std::int64_t(y) + dy;
            if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= other.width || ny >= other.height) continue;
            if (max_channel_difference(value, px(other, std::uint32_t(nx), std::uint32_t(ny))) <= channel) return true;
        }
    return false;
}

std::size_t bucket_of(int d) {
    std::size_t b = 0;
    while (d > histogram_upper[b]) ++b;
    return b;
}

bool well_formed(const image_rgba8& img) { return img.pixels.size() == std::size_t(img.width) * img.height * 4; }

}  // namespace

result<diff_stats> diff(const image_rgba8& actual, const image_rgba8& expected, const tolerance& t) {
    if (!well_formed(actual) || !well_formed(expected))
        return make_error(log_code::invalid_argument, "image data does not match its size");
    if (actual.width != expected.width || actual.height != expected.height)
        return make_error(log_code::invalid_argument,
                          "sizes differ: " + std::to_string(actual.width) + "x" + std::to_string(actual.height) +
                              " against " + std::to_string(expected.width) + "x" + std::to_string(expected.height) +
                              "; images of different sizes cannot be compared");
    diff_stats s;
    s.width = actual.width;
    s.height = actual.height;
    double sum = 0.0, sum_sq = 0.0;
    for (std::uint32_t y = 0; y < s.height; ++y)
        for (std::uint32_t x = 0; x < s.width; ++x) {
            const std::uint8_t* a = px(actual, x, y);
            const std::uint8_t* e = px(expected, x, y);
            int worst = 0;
            for (int c = 0; c < 4; ++c) {
                const int d = std::abs(int(a[c]) - int(e[c]));
                s.max_difference[c] = std::max(s.max_difference[c], d);
                worst = std::max(worst, d);
                sum += d;
                sum_sq += double(d) * d;
            }
            ++s.histogram[bucket_of(worst)];
            if (worst <= t.channel) continue;
            ++s.differing;
            if (!s.bounds.empty) {
                s.bounds.x0 = std::min(s.bounds.x0, x), s.bounds.x1 = std::max(s.bounds.x1, x);
                s.bounds.y0 = std::min(s.bounds.y0, y), s.bounds.y1 = std::max(s.bounds.y1, y);
            } else {
                s.bounds = {x, y, x, y, false};
            }
            if (t.shift > 0 && found_nearby(a, expected, x, y, t.shift, t.channel) &&
                found_nearby(e, actual, x, y, t.shift, t.channel))
                ++s.excused;
        }
    const double n = std::max<double>(1.0, double(s.pixels()));
    s.mean_difference = sum / (n * 4.0);
    const double mse = sum_sq / (n * 4.0);
    s.psnr = mse == 0.0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
    s.fraction = double(s.differing - s.excused) / n;
    s.shifted_fraction = double(s.excused) / n;
    s.within = s.fraction <= t.max_fraction && s.shifted_fraction <= t.max_shifted_fraction;
    return s;
}

image_rgba8 difference_image(const image_rgba8& actual, const image_rgba8& expected, int gain) {
    image_rgba8 out{actual.width, actual.height, std::vector<std::uint8_t>(actual.pixels.size())};
    for (std::size_t i = 0; i + 3 < out.pixels.size() && i + 3 < expected.pixels.size(); i += 4) {
        for (int c = 0; c < 3; ++c) {
            // Alpha differences show in every colour channel: an opaque image has no other way to show them.
            const int d = std::max(std::abs(int(actual.pixels[i + c]) - int(expected.pixels[i + c])),
                                   std::abs(int(actual.pixels[i + 3]) - int(expected.pixels[i + 3])));
            out.pixels[i + c] = std::uint8_t(std::min(255, d * gain));
        }
        out.pixels[i + 3] = 255;
    }
    return out;
}

image_rgba8 error_mask(const image_rgba8& actual, const image_rgba8& expected, const tolerance& t) {
    image_rgba8 out{actual.width, actual.height, std::vector<std::uint8_t>(actual.pixels.size())};
    if (actual.width != expected.width || actual.height != expected.height) return out;
    for (std::uint32_t y = 0; y < actual.height; ++y)
        for (std::uint32_t x = 0; x < actual.width; ++x) {
            const std::uint8_t* a = px(actual, x, y);
            const std::uint8_t* e = px(expected, x, y);
            std::uint8_t* o = &out.pixels[(std::size_t(y) * out.width + x) * 4];
            o[3] = 255;
            if (max_channel_difference(a, e) <= t.channel) {
                const int luminance = (e[0] * 54 + e[1] * 183 + e[2] * 19) >> 8;
                o[0] = 0, o[1] = std::uint8_t(32 + luminance / 3), o[2] = 0;
            } else if (t.shift > 0 && found_nearby(a, expected, x, y, t.shift, t.channel) &&
                       found_nearby(e, actual, x, y, t.shift, t.channel)) {
                o[0] = 255, o[1] = 255, o[2] = 0;
            } else {
                o[0] = 255, o[1] = 0, o[2] = 0;
            }
        }
    return out;
}

std::string summary(const diff_stats& s) {
    if (s.differing == 0 && s.max_difference == std::array<int, 4>{}) return "equal";
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "%s: %llu of %llu pixels over the tolerance (%.4f%%), %llu excused by the edge shift; "
                  "max |d| r %d g %d b %d a %d; mean |d| %.4f; PSNR %.2f dB",
                  s.within ? "within tolerance" : "differs", (unsigned long long)s.differing,
                  (unsigned long long)s.pixels(), 100.0 * double(s.differing) / double(std::max<std::uint64_t>(1, s.pixels())),
                  (unsigned long long)s.excused, s.max_difference[0], s.max_difference[1], s.max_difference[2],
                  s.max_difference[3], s.mean_difference, s.psnr);
    std::string out = buf;
    if (!s.bounds.empty)
        out += "; differing pixels in x " + std::to_string(s.bounds.x0) + ".." + std::to_string(s.bounds.x1) + ", y " +
               std::to_string(s.bounds.y0) + ".." + std::to_string(s.bounds.y1) + " (rows counted from the bottom of the picture)";
    return out;
}

std::string to_json(const diff_stats& s, const tolerance& t) {
    nlohmann::ordered_json j;
    j["width"] = s.width;
    j["height"] = s.height;
    j["equal"] = s.within;
    j["tolerance"] = {{"channel", t.channel}, {"max_fraction", t.max_fraction}, {"shift", t.shift},
                      {"max_shifted_fraction", t.max_shifted_fraction}};
    j["max_difference"] = {{"r", s.max_difference[0]}, {"g", s.max_difference[1]}, {"b", s.max_difference[2]},
                           {"a", s.max_difference[3]}};
    j["mean_difference"] = s.mean_difference;
    j["differing_pixels"] = s.differing;
    j["excused_pixels"] = s.excused;
    j["differing_fraction"] = s.fraction;
    j["psnr_db"] = std::isinf(s.psnr) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(s.psnr);
    nlohmann::ordered_json h = nlohmann::ordered_json::array();
    int lower = 0;
    for (std::size_t b = 0; b < s.histogram.size(); ++b) {
        h.push_back({{"from", lower}, {"to", histogram_upper[b]}, {"pixels", s.histogram[b]}});
        lower = histogram_upper[b] + 1;
    }
    j["histogram"] = h;
    if (s.bounds.empty)
        j["bounds"] = nullptr;
    else
        j["bounds"] = {{"x0", s.bounds.x0}, {"y0", s.bounds.y0}, {"x1", s.bounds.x1}, {"y1", s.bounds.y1}};
    return j.dump(2);
}

}  // namespace pace::compare
