/// \file
/// Lines of a JSON text's object keys, in document order, so errors about a parsed value can say
/// where it was: nlohmann-json keeps no positions once parsed, but an ordered_json walked depth
/// first meets its keys in the order they appear in the text.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace pace::config {

/// The 1-based line of every object key, in the order the keys appear.
std::vector<int> key_lines(std::string_view text);
/// The offset of the first bracket that opens level max_depth + 1 (strings skipped), if any.
std::optional<std::size_t> first_too_deep(std::string_view text, int max_depth);
/// The 1-based line of byte `offset`.
int line_of(std::string_view text, std::size_t offset);

}  // namespace pace::config
