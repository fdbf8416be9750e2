#include "svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace pace::pacemark {

namespace {

std::string escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '&') out += "&amp;";
        else out += c;
    }
    return out;
}

// 1234567 -> "1.23M"; 8000 -> "8k"; 0.5 -> "0.5".
std::string short_number(double v) {
    char buf[32];
    const double a = std::fabs(v);
    if (a >= 1e9) std::snprintf(buf, sizeof buf, "%.3gG", v / 1e9);
    else if (a >= 1e6) std::snprintf(buf, sizeof buf, "%.3gM", v / 1e6);
    else if (a >= 1e3) std::snprintf(buf, sizeof buf, "%.3gk", v / 1e3);
    else std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

// A tick step of 1, 2 or 5 times a power of ten giving about `n` ticks over [0, max].
double nice_step(double max, int n) {
    const double raw = max / n;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (raw <= m * p) return m * p;
    return 10 * p;
}

// The footnote's lines, each wrapped at a space to at most `width` characters (a long command
// line would otherwise run off the picture).
std::vector<std::string> wrap(const std::string& text, std::size_t width) {
    constexpr std::size_t indent = 4;  // of continuation lines
    width = std::max(width, 2 * indent);
    std::vector<std::string> lines;
    for (std::size_t at = 0; at < text.size();) {
        const std::size_t nl = std::min(text.find('\n', at), text.size());
        std::string line = text.substr(at, nl - at);
        for (bool continued = false; line.size() > width; continued = true) {
            // A cut inside a continuation's own indent would give back a line as long as the
            // one cut, for ever: only a space after it counts.
            std::size_t cut = line.rfind(' ', width);
            if (cut == std::string::npos || cut <= (continued ? indent : 0)) cut = width;
            lines.push_back(line.substr(0, cut));
            line = std::string(indent, ' ') + line.substr(line[cut] == ' ' ? cut + 1 : cut);
        }
        lines.push_back(line);
        at = nl + 1;
    }
    return lines;
}

}  // namespace

std::vector<std::string> wrap_footnote(const std::string& text, std::size_t width) { return wrap(text, width); }

std::string to_svg(const plot& p) {
    constexpr double W = 760, left = 90, right = 180, top = 50, bottom = 90;
    // 11-pixel text averages under 6.5 pixels a character.
    const std::vector<std::string> notes = wrap(p.footnote, std::size_t((W - left - 10) / 6.5));
    // Room for two footnote lines below the axis label; the picture grows for more.
    const double H = 460 + 15.0 * double(std::max<std::size_t>(notes.size(), 2) - 2);
    const double pw = W - left - right, ph = 460 - top - bottom;
    double x_min = INFINITY, x_max = -INFINITY, y_max = 0;
    for (const plot_series& s : p.series)
        for (auto [x, y] : s.points) x_min = std::min(x_min, x), x_max = std::max(x_max, x), y_max = std::max(y_max, y);
    if (!std::isfinite(x_min)) x_min = 0, x_max = 1;
    if (y_max <= 0) y_max = 1;
    if (p.log_x) {
        x_min = std::pow(10.0, std::floor(std::log10(std::max(x_min, 1e-9))));
        x_max = std::pow(10.0, std::ceil(std::log10(std::max(x_max, x_min * 10))));
    } else {
        x_min = std::min(0.0, x_min);
        x_max = x_max + nice_step(x_max - x_min, 8) * 0.5;
    }
    const double y_step = nice_step(y_max * 1.1, 6);
    const double y_top = std::ceil(y_max * 1.1 / y_step) * y_step;
    auto sx = [&](double x) {
        const double t = p.log_x ? (std::log10(x) - std::log10(x_min)) / (std::log10(x_max) - std::log10(x_min))
                                 : (x - x_min) / (x_max - x_min);
        return left + t * pw;
    };
    auto sy = [&](double y) { return top + ph - y / y_top * ph; };

    std::string o;
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\" "
                  "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
                  W, H, W, H);
    o += buf;
    std::snprintf(buf, sizeof buf, "<text x=\"%.0f\" y=\"28\" font-size=\"16\" font-weight=\"bold\">%s</text>\n", left,
                  escape(p.title).c_str());
    o += buf;
    // Grid and y ticks.
    for (double y = 0; y <= y_top + 1e-9; y += y_step) {
        std::snprintf(buf, sizeof buf,
                      "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/>\n"
                      "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">%s</text>\n",
                      left, sy(y), left + pw, sy(y), left - 8, sy(y) + 4, short_number(y).c_str());
        o += buf;
    }
    // X ticks: decades on a log axis, a nice step otherwise.
    std::vector<double> xticks;
    if (p.log_x)
        for (double x = x_min; x <= x_max * 1.0001; x *= 10) xticks.push_back(x);
    else
        for (double step = p.integer_x ? std::max(1.0, std::round(nice_step(x_max - x_min, 8))) : nice_step(x_max - x_min, 8), x = std::ceil(x_min / step) * step; x <= x_max + 1e-9; x += step)
            xticks.push_back(x);
    for (double x : xticks) {
        std::snprintf(buf, sizeof buf,
                      "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#eee\"/>\n"
                      "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%s</text>\n",
                      sx(x), top, sx(x), top + ph, sx(x), top + ph + 18, short_number(x).c_str());
        o += buf;
    }
    std::snprintf(buf, sizeof buf,
                  "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" stroke=\"#444\"/>\n"
                  "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%s</text>\n"
                  "<text transform=\"translate(22 %.1f) rotate(-90)\" text-anchor=\"middle\">%s</text>\n",
                  left, top, pw, ph, left + pw / 2, top + ph + 42, escape(p.x_label).c_str(), top + ph / 2,
                  escape(p.y_label).c_str());
    o += buf;
    // Series, then the legend.
    double legend_y = top + 10;
    for (const plot_series& s : p.series) {
        std::string pts;
        for (auto [x, y] : s.points) {
            std::snprintf(buf, sizeof buf, "%.1f,%.1f ", sx(x), sy(y));
            pts += buf;
        }
        std::snprintf(buf, sizeof buf, "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"2\"%s points=\"%s\"/>\n",
                      s.color.c_str(), s.dashed ? " stroke-dasharray=\"6 4\"" : "", pts.c_str());
        o += buf;
        for (auto [x, y] : s.points) {
            std::snprintf(buf, sizeof buf, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3.5\" fill=\"%s\"><title>%s: %s at %s</title></circle>\n",
                          sx(x), sy(y), s.color.c_str(), escape(s.name).c_str(), short_number(y).c_str(),
                          short_number(x).c_str());
            o += buf;
            if (s.labels) {
                std::snprintf(buf, sizeof buf, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\" fill=\"%s\">%s</text>\n",
                              sx(x), sy(y) - 9, s.color.c_str(), short_number(y).c_str());
                o += buf;
            }
        }
        std::snprintf(buf, sizeof buf,
                      "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" stroke-width=\"2\"%s/>\n"
                      "<text x=\"%.1f\" y=\"%.1f\">%s</text>\n",
                      left + pw + 14, legend_y, left + pw + 40, legend_y, s.color.c_str(),
                      s.dashed ? " stroke-dasharray=\"6 4\"" : "", left + pw + 46, legend_y + 4, escape(s.name).c_str());
        o += buf;
        legend_y += 20;
    }
    // The footnote, one <text> per line.
    double note_y = 460 - 34;
    for (const std::string& line : notes) {
        o += "<text x=\"" + std::to_string(int(left)) + "\" y=\"" + std::to_string(int(note_y)) +
             "\" font-size=\"11\" fill=\"#555\" xml:space=\"preserve\">" + escape(line) + "</text>\n";
        note_y += 15;
    }
    o += "</svg>\n";
    return o;
}

}  // namespace pace::pacemark
