// pacemark's SVG charts: the footnote wraps at spaces and always ends, whatever the text.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../../bench/pacemark/svg_plot.hpp"

namespace pace::pacemark {
namespace {

TEST(svg_plot, a_footnote_wraps_at_spaces_to_its_width) {
    const auto lines = wrap_footnote("one two three four five six seven", 12);
    EXPECT_EQ(lines, (std::vector<std::string>{"one two", "    three", "    four", "    five six", "    seven"}));
}

// A continuation with no space after its indent looped for ever, growing (a --sweep of about
// 26 points gave such a footnote): it is cut at the width.
TEST(svg_plot, a_continuation_with_no_space_after_its_indent_is_cut_and_ends) {
    const std::string text = "points " + std::string(300, 'x');
    const auto lines = wrap_footnote(text, 100);
    ASSERT_EQ(lines.size(), 5u);  // "points", then 96, 96, 96 and 12 x's after the indent
    std::size_t xs = 0;
    for (const std::string& l : lines) {
        EXPECT_LE(l.size(), 100u) << l;
        for (char c : l) xs += c == 'x';
    }
    EXPECT_EQ(xs, 300u);  // nothing lost
    EXPECT_NE(to_svg({.title = "t", .footnote = text}).find("xxxx"), std::string::npos);
}

}  // namespace
}  // namespace pace::pacemark
