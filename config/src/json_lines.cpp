#include "pace/config/json_lines.hpp"

#include <cctype>

namespace pace::config {

std::vector<int> key_lines(std::string_view text) {
    std::vector<int> lines;
    int line = 1;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '\n') ++line;
        if (c != '"') continue;
        // A string: skip to its closing quote, minding escapes; a string followed by ':' is a key.
        const int start_line = line;
        std::size_t j = i + 1;
        for (; j < text.size() && text[j] != '"'; ++j) {
            if (text[j] == '\\') ++j;
            else if (text[j] == '\n') ++line;
        }
        std::size_t k = j + 1;
        while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k]))) {
            if (text[k] == '\n') ++line;
            ++k;
        }
        if (k < text.size() && text[k] == ':') lines.push_back(start_line);
        i = k - 1;
    }
    return lines;
}

std::optional<std::size_t> first_too_deep(std::string_view text, int max_depth) {
    int depth = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '"') {
            for (++i; i < text.size() && text[i] != '"'; ++i)
                if (text[i] == '\\') ++i;
        } else if (c == '[' || c == '{') {
            if (++depth > max_depth) return i;
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return std::nullopt;
}

int line_of(std::string_view text, std::size_t offset) {
    int line = 1;
    for (std::size_t i = 0; i < offset && i < text.size(); ++i) line += text[i] == '\n';
    return line;
}

}  // namespace pace::config
