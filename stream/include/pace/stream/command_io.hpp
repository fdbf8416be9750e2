/// \file
/// Command streams as text (a readable dump that parses back into the same stream) and as a
/// binary file that any backend can replay.
#pragma once

#include <filesystem>
#include <string>

#include "pace/stream/command_stream.hpp"
#include "pace/base/result.hpp"

namespace pace {

/// One command per line: `draw_indexed index_count=6 first_index=0 ...`. Blobs print as a quoted
/// string when they are plain text, else as hex (`x:0a1b...`). Floats print with enough digits
/// to round-trip exactly.
std::string to_text(const command_stream& stream);
/// A stream from its text form (to_text); errors name the line and field.
result<command_stream> parse_text(std::string_view text);

/// Writes the stream's binary form (its two arenas, with a header) to `path`.
status save_stream(const command_stream& stream, const std::filesystem::path& path);
/// A file of at most max_stream_file_bytes (file_io.hpp); every header and blob is checked.
result<command_stream> load_stream(const std::filesystem::path& path);
/// The same from the file's bytes; `name` stands for the file in errors.
result<command_stream> load_stream_bytes(std::span<const std::byte> bytes, std::string_view name = "<memory>");

}  // namespace pace
