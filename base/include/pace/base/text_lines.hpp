/// \file
/// Text inputs read a line at a time (OBJ, MTL, the command stream's text form): one way to cut
/// lines and one rule for what a text line may hold.
#pragma once

#include <string_view>

namespace pace {

/// The next line of `text`, without its "\n" or "\r\n"; `text` moves past it.
inline std::string_view next_line(std::string_view& text) {
    const std::size_t nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return line;
}

/// The first control character in a line (a tab is text), or -1 when there is none.
inline int control_character(std::string_view line) {
    for (char ch : line) {
        const auto c = static_cast<unsigned char>(ch);
        if ((c < 0x20 && c != '\t') || c == 0x7f) return c;
    }
    return -1;
}

}  // namespace pace
