// A line chart as SVG text: axes with ticks, one polyline per series with its points labelled,
// a legend and a footnote. Small on purpose: pacemark's sweeps are a handful of points.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace pace::pacemark {

struct plot_series {
    std::string name;
    std::string color;  // CSS colour
    std::vector<std::pair<double, double>> points;
    bool dashed = false;
    bool labels = true;  // print each point's y value beside it
};

struct plot {
    std::string title;
    std::string x_label, y_label;
    bool log_x = false;
    bool integer_x = false;  // ticks only at whole numbers (thread counts)
    std::vector<plot_series> series;
    std::string footnote;  // e.g. the machine and the command
};

std::string to_svg(const plot& p);

// The footnote's lines as to_svg draws them: each wrapped at a space to at most `width`
// characters, continuations indented.
std::vector<std::string> wrap_footnote(const std::string& text, std::size_t width);

}  // namespace pace::pacemark
