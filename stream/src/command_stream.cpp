#include "pace/stream/command_stream.hpp"

#include <string>

#include "pace/base/hash.hpp"

namespace pace {

namespace {

// Hashes one field by value, so padding and blob placement never change a hash.
struct field_hasher {
    const command_stream& stream;
    std::uint64_t& h;

    template <class T>
    void operator()(const char*, const T& v) {
        if constexpr (std::is_same_v<T, blob>) {
            h = fnv1a_value(v.size, h);
            h = fnv1a(stream.data(v), h);
        } else if constexpr (std::is_same_v<T, glm::vec4>) {
            for (int i = 0; i < 4; ++i) h = fnv1a_value(v[i], h);
        } else if constexpr (requires { v.generation; }) {
            h = fnv1a_value(v.index, h);
            h = fnv1a_value(v.generation, h);
        } else {
            h = fnv1a_value(v, h);
        }
    }
};

template <class C>
constexpr std::uint32_t record_size() {
    return static_cast<std::uint32_t>((sizeof(command_stream::header) + sizeof(C) + command_stream::alignment - 1) /
                                      command_stream::alignment * command_stream::alignment);
}

std::uint32_t expected_size(command_type t) {
    switch (t) {
#define PACE_SIZE_CASE(name, scope) \
    case command_type::name: return record_size<name##_cmd>();
        PACE_COMMAND_LIST(PACE_SIZE_CASE)
#undef PACE_SIZE_CASE
        case command_type::count: break;
    }
    return 0;
}

}  // namespace

std::uint32_t stream_counts::state_changes() const {
    return of(command_type::bind_pipeline) + of(command_type::bind_vertex_buffer) +
           of(command_type::bind_index_buffer) + of(command_type::bind_parameters) +
           of(command_type::bind_instances);
}

blob command_stream::add_data(std::span<const std::byte> bytes) {
    auto [b, ptr] = allocate_data(bytes.size());
    if (!bytes.empty()) std::memcpy(ptr, bytes.data(), bytes.size());
    return b;
}

blob command_stream::add_text(std::string_view text) { return add_data(std::as_bytes(std::span(text.data(), text.size()))); }

std::pair<blob, std::byte*> command_stream::allocate_data(std::size_t size) {
    // Keep blobs 16-byte aligned so instance matrices can be written in place.
    const std::size_t at = (data_.size() + 15) / 16 * 16;
    data_.resize(at + size);
    return {blob{at, size}, data_.data() + at};
}

void command_stream::append(const command_stream& other) { replay(other, *this); }

void command_stream::append(const command_stream& other, std::size_t from, std::size_t to) {
    replay(other, from, to, *this);
}

void command_stream::clear() {
    commands_.clear();
    data_.clear();
    counts_ = {};
}

void command_stream::reserve(std::size_t command_bytes, std::size_t data_bytes) {
    commands_.reserve(command_bytes);
    data_.reserve(data_bytes);
}

std::size_t command_stream::command_count() const {
    std::size_t n = 0;
    for (std::uint32_t c : counts_.commands) n += c;
    return n;
}

std::uint64_t command_stream::hash() const {
    std::uint64_t h = fnv_offset;
    pace::dispatch(*this, [&](const auto& c) {
        h = fnv1a_value(static_cast<std::uint16_t>(c.type), h);
        visit_fields(c, field_hasher{*this, h});
    });
    return h;
}

void replay(const command_stream& from, command_stream& to) { replay(from, 0, from.command_bytes(), to); }

void replay(const command_stream& from, std::size_t begin, std::size_t end, command_stream& to) {
    pace::dispatch(from, begin, end, [&](auto c) {
        visit_fields(c, [&](const char*, auto& v) {
            if constexpr (std::is_same_v<std::remove_cvref_t<decltype(v)>, blob>) v = to.add_data(from.data(v));
        });
        to.push(c);
    });
}

result<command_stream> command_stream::from_arenas(std::vector<std::byte> commands, std::vector<std::byte> data) {
    std::size_t at = 0;
    std::size_t index = 0;
    while (at < commands.size()) {
        if (commands.size() - at < sizeof(header))
            return make_error(log_code::parse_error, "command " + std::to_string(index) + ": truncated header");
        header h;
        std::memcpy(&h, commands.data() + at, sizeof h);
        if (static_cast<std::size_t>(h.type) >= command_type_count)
            return make_error(log_code::parse_error, "command " + std::to_string(index) + ": unknown type " +
                                                         std::to_string(static_cast<unsigned>(h.type)));
        if (h.size != expected_size(h.type) || commands.size() - at < h.size)
            return make_error(log_code::parse_error, "command " + std::to_string(index) + " (" +
                                                         std::string(to_string(h.type)) + "): bad size " +
                                                         std::to_string(h.size));
        at += h.size;
        ++index;
    }
    command_stream raw;
    raw.commands_ = std::move(commands);
    raw.data_ = std::move(data);
    std::string bad;
    pace::dispatch(raw, [&](const auto& c) {
        visit_fields(c, [&](const char* field, const auto& v) {
            if constexpr (std::is_same_v<std::remove_cvref_t<decltype(v)>, blob>) {
                if (bad.empty() && (v.offset > raw.data_.size() || v.size > raw.data_.size() - v.offset))
                    bad = std::string(to_string(c.type)) + "." + field + ": blob outside the data arena";
            }
        });
    });
    if (!bad.empty()) return make_error(log_code::parse_error, bad);
    command_stream out;
    replay(raw, out);
    return out;
}

std::string_view to_string(command_type type) {
    switch (type) {
#define PACE_COMMAND_NAME(name, scope) \
    case command_type::name: return #name;
        PACE_COMMAND_LIST(PACE_COMMAND_NAME)
#undef PACE_COMMAND_NAME
        case command_type::count: break;
    }
    return "unknown";
}

}  // namespace pace
