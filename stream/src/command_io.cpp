#include "pace/stream/command_io.hpp"

#include <charconv>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "pace/base/file_io.hpp"
#include "pace/base/text_lines.hpp"

namespace pace {

namespace {

constexpr char file_magic[8] = {'P', 'A', 'C', 'E', 'C', 'M', 'D', '1'};

bool is_plain_text(std::span<const std::byte> bytes) {
    for (std::byte b : bytes) {
        const auto c = static_cast<unsigned char>(b);
        if (c < 0x20 || c > 0x7e || c == '"' || c == '\\') return false;
    }
    return true;
}

struct field_printer {
    const command_stream& stream;
    std::string& out;

    void put(const char* fmt, auto... args) {
        char buf[64];
        const int n = std::snprintf(buf, sizeof buf, fmt, args...);
        out.append(buf, static_cast<std::size_t>(n));
    }

    template <class T>
    void operator()(const char* name, const T& v) {
        out += ' ';
        out += name;
        out += '=';
        if constexpr (std::is_same_v<T, blob>) {
            const std::span<const std::byte> bytes = stream.data(v);
            if (is_plain_text(bytes)) {
                out += '"';
                out += stream.text(v);
                out += '"';
            } else {
                out += "x:";
                for (std::byte b : bytes) put("%02x", static_cast<unsigned>(b));
            }
        } else if constexpr (std::is_same_v<T, glm::vec4>) {
            put("%.9g,%.9g,%.9g,%.9g", double(v.x), double(v.y), double(v.z), double(v.w));
        } else if constexpr (std::is_same_v<T, float>) {
            put("%.9g", double(v));
        } else if constexpr (requires { v.generation; }) {
            put("%u:%u", v.index, v.generation);
        } else if constexpr (std::is_signed_v<T>) {
            put("%lld", static_cast<long long>(v));
        } else {
            put("%llu", static_cast<unsigned long long>(v));
        }
    }
};

// Splits a line into the command name and name=value tokens; quoted values may hold spaces.
std::vector<std::string_view> tokenize(std::string_view line) {
    std::vector<std::string_view> tokens;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && line[i] == ' ') ++i;
        if (i >= line.size()) break;
        const std::size_t start = i;
        bool quoted = false;
        while (i < line.size() && (quoted || line[i] != ' ')) {
            if (line[i] == '"') quoted = !quoted;
            ++i;
        }
        tokens.push_back(line.substr(start, i - start));
    }
    return tokens;
}

template <class T>
bool parse_number(std::string_view s, T& v) {
    if constexpr (std::is_same_v<T, float>) {
        // from_chars for float is in libstdc++ 11+; strtof keeps us portable.
        std::string tmp(s);
        char* end = nullptr;
        v = std::strtof(tmp.c_str(), &end);
        return end == tmp.c_str() + tmp.size() && !tmp.empty();
    } else {
        auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        return ec == std::errc() && p == s.data() + s.size();
    }
}

struct field_parser {
    std::span<const std::string_view> tokens;  // name=value, in field order
    command_stream& out;
    std::size_t next = 0;
    std::string problem;

    template <class T>
    void operator()(const char* name, T& v) {
        if (!problem.empty()) return;
        if (next >= tokens.size()) {
            problem = std::string("missing field '") + name + "'";
            return;
        }
        const std::string_view tok = tokens[next++];
        const std::size_t eq = tok.find('=');
        if (eq == std::string_view::npos || tok.substr(0, eq) != name) {
            problem = std::string("expected field '") + name + "', found '" + std::string(tok) + "'";
            return;
        }
        const std::string_view value = tok.substr(eq + 1);
        if (!parse_value(value, v)) problem = std::string("bad value for '") + name + "': " + std::string(value);
    }

    bool parse_value(std::string_view s, blob& v) {
        if (s.size() >= 2 && s.front() == '"' && s.back() == '"') {
            v = out.add_text(s.substr(1, s.size() - 2));
            return true;
        }
        if (s.substr(0, 2) != "x:" || s.size() % 2 != 0) return false;
        std::vector<std::byte> bytes((s.size() - 2) / 2);
        for (std::size_t i = 0; i < bytes.size(); ++i) {
            unsigned b = 0;
            auto [p, ec] = std::from_chars(s.data() + 2 + 2 * i, s.data() + 4 + 2 * i, b, 16);
            if (ec != std::errc() || p != s.data() + 4 + 2 * i) return false;
            bytes[i] = static_cast<std::byte>(b);
        }
        v = out.add_data(bytes);
        return true;
    }
    bool parse_value(std::string_view s, glm::vec4& v) {
        for (int i = 0; i < 4; ++i) {
            const std::size_t comma = i < 3 ? s.find(',') : s.size();
            if (comma == std::string_view::npos || !parse_number(s.substr(0, comma), v[i])) return false;
            s = i < 3 ? s.substr(comma + 1) : std::string_view{};
        }
        return true;
    }
    template <class T>
    bool parse_value(std::string_view s, T& v) {
        if constexpr (requires { v.generation; }) {
            const std::size_t colon = s.find(':');
            return colon != std::string_view::npos && parse_number(s.substr(0, colon), v.index) &&
                   parse_number(s.substr(colon + 1), v.generation);
        } else {
            return parse_number(s, v);
        }
    }
};

}  // namespace

std::string to_text(const command_stream& stream) {
    std::string out;
    dispatch(stream, [&](const auto& c) {
        out += to_string(c.type);
        visit_fields(c, field_printer{stream, out});
        out += '\n';
    });
    return out;
}

result<command_stream> parse_text(std::string_view text) {
    command_stream out;
    std::size_t line_no = 0;
    while (!text.empty()) {
        const std::string_view line = next_line(text);
        ++line_no;
        if (line.empty() || line.front() == '#') continue;
        const std::vector<std::string_view> tokens = tokenize(line);
        if (tokens.empty()) continue;  // spaces only
        const std::string_view name = tokens.front();
        const std::span<const std::string_view> fields = std::span(tokens).subspan(1);
        std::string problem = "unknown command '" + std::string(name) + "'";
#define PACE_PARSE_CASE(cmd, scope)                                                      \
    if (name == #cmd) {                                                            \
        cmd##_cmd c;                                                               \
        field_parser p{fields, out, 0, {}};                                             \
        visit_fields(c, p);                                                        \
        if (p.problem.empty() && p.next != fields.size())                          \
            p.problem = "unexpected '" + std::string(fields[p.next]) + "'";        \
        problem = p.problem;                                                       \
        if (problem.empty()) out.cmd(c);                                           \
    }
        PACE_COMMAND_LIST(PACE_PARSE_CASE)
#undef PACE_PARSE_CASE
        if (!problem.empty())
            return make_error(log_code::parse_error, "line " + std::to_string(line_no) + ": " + problem);
    }
    return out;
}

status save_stream(const command_stream& stream, const std::filesystem::path& path) {
    std::ofstream f(path, std::ios::binary);
    if (!f) return make_error(log_code::io_error, "cannot write " + path.string());
    // The commands written field by field into zeroed records: the arena's copy of a command holds
    // its struct's padding as the stack left it, and a file carries no such bytes.
    std::vector<std::byte> commands;
    commands.reserve(stream.command_bytes());
    dispatch(stream, [&](const auto& c) {
        using C = std::remove_cvref_t<decltype(c)>;
        constexpr std::uint32_t size = static_cast<std::uint32_t>(
            (sizeof(command_stream::header) + sizeof(C) + command_stream::alignment - 1) / command_stream::alignment *
            command_stream::alignment);
        const std::size_t at = commands.size();
        commands.resize(at + size);
        const command_stream::header h{C::type, 0, size};
        std::memcpy(commands.data() + at, &h, sizeof h);
        std::byte* payload = commands.data() + at + sizeof h;
        visit_fields(c, [&](const char*, const auto& v) {
            std::memcpy(payload + (reinterpret_cast<const std::byte*>(&v) - reinterpret_cast<const std::byte*>(&c)), &v, sizeof v);
        });
    });
    const std::uint64_t sizes[2] = {commands.size(), stream.data_bytes()};
    f.write(file_magic, sizeof file_magic);
    f.write(reinterpret_cast<const char*>(sizes), sizeof sizes);
    f.write(reinterpret_cast<const char*>(commands.data()), std::streamsize(sizes[0]));
    f.write(reinterpret_cast<const char*>(stream.data_arena().data()), std::streamsize(sizes[1]));
    if (!f) return make_error(log_code::io_error, "write failed: " + path.string());
    return {};
}

result<command_stream> load_stream(const std::filesystem::path& path) {
    auto bytes = read_file(path, max_stream_file_bytes, "command stream file");
    if (!bytes) return bytes.err();
    return load_stream_bytes(std::as_bytes(std::span(bytes->data(), bytes->size())), path.string());
}

result<command_stream> load_stream_bytes(std::span<const std::byte> bytes, std::string_view name) {
    const std::string file(name);
    char magic[sizeof file_magic];
    std::uint64_t sizes[2] = {};
    constexpr std::size_t header_size = sizeof magic + sizeof sizes;
    if (bytes.size() < header_size || std::memcmp(bytes.data(), file_magic, sizeof magic) != 0)
        return make_error(log_code::parse_error, file + ": not a Pace command stream file");
    std::memcpy(sizes, bytes.data() + sizeof magic, sizeof sizes);
    const std::uint64_t body = bytes.size() - header_size;
    if (sizes[0] > body || sizes[1] > body - sizes[0] || sizes[0] + sizes[1] != body)
        return make_error(log_code::parse_error, file + ": sizes in the header do not match the file");
    const std::byte* at = bytes.data() + header_size;
    std::vector<std::byte> commands(at, at + sizes[0]), data(at + sizes[0], at + sizes[0] + sizes[1]);
    auto stream = command_stream::from_arenas(std::move(commands), std::move(data));
    if (!stream) return make_error(stream.err().code, file + ": " + stream.err().message);
    return stream;
}

}  // namespace pace
