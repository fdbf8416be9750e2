/// \file
/// The command stream: POD commands in one linear arena plus a data arena for blobs. The render
/// queue records into it, a backend executes it, and it can be hashed, dumped and replayed.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstring>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "pace/stream/commands.hpp"
#include "pace/base/result.hpp"

namespace pace {

/// What a stream holds, counted as it is recorded: commands, draws, passes.
struct stream_counts {
    std::array<std::uint32_t, command_type_count> commands{};  ///< by command_type
    std::uint64_t draws = 0;      ///< draw_indexed, and each record of a draw_indexed_indirect
    std::uint64_t instances = 0;  ///< of the direct draws (and triangles)
    std::uint64_t triangles = 0;  ///< of the direct draws

    /// Commands of type `t`.
    std::uint32_t of(command_type t) const { return commands[static_cast<std::size_t>(t)]; }
    /// Binds of pipelines, buffers, parameters and instance ranges: the state changes.
    std::uint32_t state_changes() const;
};

/// A frame's commands as plain data in one arena, recorded by the frame and executed by a backend.
class command_stream {
public:
    /// The header each command starts with: its type and size.
    struct header {
        command_type type{};  ///< the command
        std::uint16_t reserved{};  ///< zero
        std::uint32_t size{};  ///< bytes of header + payload, a multiple of alignment
    };
    static constexpr std::size_t alignment = 8;  ///< Bytes every command's record is aligned to.

    /// The recorder: one function per command, generated from command_list.inc.
#define PACE_RECORD_FN(name, scope) \
    void name(const name##_cmd& c) { push(c); }
    PACE_COMMAND_LIST(PACE_RECORD_FN)
#undef PACE_RECORD_FN

    /// Records a command (the generated recorder functions call it).
    template <class C>
    void push(const C& c) {
        static_assert(std::is_trivially_copyable_v<C> && alignof(C) <= alignment);
        constexpr std::uint32_t size = static_cast<std::uint32_t>(
            (sizeof(header) + sizeof(C) + alignment - 1) / alignment * alignment);
        const std::size_t at = commands_.size();
        commands_.resize(at + size);
        const header h{C::type, 0, size};
        std::memcpy(commands_.data() + at, &h, sizeof h);
        std::memcpy(commands_.data() + at + sizeof h, &c, sizeof c);
        count(c);
    }

    /// Copies bytes into the data arena.
    blob add_data(std::span<const std::byte> bytes);
    /// Copies text into the data arena (a label).
    blob add_text(std::string_view text);
    /// Reserves bytes in the data arena for the caller to fill (e.g. instance transforms).
    /// The pointer stays valid until the next add/allocate.
    std::pair<blob, std::byte*> allocate_data(std::size_t size);

    /// The bytes of `b`.
    std::span<const std::byte> data(blob b) const { return {data_.data() + b.offset, b.size}; }
    /// The bytes of `b`, as text.
    std::string_view text(blob b) const {
        return {reinterpret_cast<const char*>(data_.data() + b.offset), b.size};
    }

    /// Appends another stream, rebasing its blobs into this stream's data arena.
    void append(const command_stream& other);
    /// Appends the commands of `other` whose headers lie in [from, to) of its command arena.
    void append(const command_stream& other, std::size_t from, std::size_t to);
    /// Forgets every command and blob (keeping the arenas' memory).
    void clear();
    /// Makes room for `command_bytes` of commands and `data_bytes` of blobs.
    void reserve(std::size_t command_bytes, std::size_t data_bytes);

    /// Whether it holds no command.
    bool empty() const { return commands_.empty(); }
    /// Bytes of commands.
    std::size_t command_bytes() const { return commands_.size(); }
    /// Bytes of blobs.
    std::size_t data_bytes() const { return data_.size(); }
    /// Commands recorded.
    std::size_t command_count() const;
    /// What it holds, counted as it was recorded.
    const stream_counts& counts() const { return counts_; }

    /// FNV-1a over every command's type, fields and blob contents: equal streams, equal hashes,
    /// independent of padding bytes and of where blobs sit in the arena.
    std::uint64_t hash() const;

    /// Rebuilds a stream from raw arenas (a file), checking every header and blob range.
    static result<command_stream> from_arenas(std::vector<std::byte> commands, std::vector<std::byte> data);

    /// The raw arenas, for dispatch and serialization.
    std::span<const std::byte> command_arena() const { return commands_; }
    /// The data arena.
    std::span<const std::byte> data_arena() const { return data_; }

private:
    template <class C>
    void count(const C& c) {
        ++counts_.commands[static_cast<std::size_t>(C::type)];
        if constexpr (C::type == command_type::draw_indexed) {
            ++counts_.draws;
            counts_.instances += c.instance_count;
            counts_.triangles += std::uint64_t(c.index_count / 3) * c.instance_count;
        }
        // An indirect draw's records are draws; their instances are known on the device only.
        if constexpr (C::type == command_type::draw_indexed_indirect) counts_.draws += c.draw_count;
    }

    std::vector<std::byte> commands_;
    std::vector<std::byte> data_;
    stream_counts counts_;
};

/// Calls h(cmd) for every command of the stream whose header lies in [from, to) of the command
/// arena (offsets at command boundaries), in order, with the command's own struct type; a
/// handler that takes h(cmd, begin, end) also gets the command's span in the arena.
template <class H>
void dispatch(const command_stream& stream, std::size_t from, std::size_t to, H&& h) {
    const std::span<const std::byte> arena = stream.command_arena();
    std::size_t at = from;
    while (at < std::min(to, arena.size())) {
        command_stream::header hd;
        std::memcpy(&hd, arena.data() + at, sizeof hd);
        const std::byte* payload = arena.data() + at + sizeof hd;
        switch (hd.type) {
#define PACE_DISPATCH_CASE(name, scope)                       \
    case command_type::name: {                          \
        name##_cmd c;                                   \
        std::memcpy(&c, payload, sizeof c);             \
        if constexpr (std::is_invocable_v<H&, const name##_cmd&, std::size_t, std::size_t>) \
            h(c, at, at + hd.size);                     \
        else                                            \
            h(c);                                       \
        break;                                          \
    }
            PACE_COMMAND_LIST(PACE_DISPATCH_CASE)
#undef PACE_DISPATCH_CASE
            case command_type::count: break;
        }
        at += hd.size;
    }
}

/// Calls h(cmd) for every command of the stream, in order.
template <class H>
void dispatch(const command_stream& stream, H&& h) {
    dispatch(stream, 0, stream.command_bytes(), std::forward<H>(h));
}

/// A command executor: one execute(const X_cmd&) member for each command of command_list.inc.
/// Backends run their streams through execute_commands, so a command added to the list that a
/// backend does not handle fails to compile there instead of being skipped.
#define PACE_EXECUTOR_REQUIRES(name, scope) &&requires(E & e, const name##_cmd& c) { e.execute(c); }
template <class E>
concept command_executor = true PACE_COMMAND_LIST(PACE_EXECUTOR_REQUIRES);
#undef PACE_EXECUTOR_REQUIRES

/// Calls e.execute(c) for every command whose header lies in [from, to) of the command arena.
template <command_executor E>
void execute_commands(const command_stream& stream, std::size_t from, std::size_t to, E& e) {
    dispatch(stream, from, to, [&](const auto& c) { e.execute(c); });
}
/// Calls e.execute(c) for every command of the stream.
template <command_executor E>
void execute_commands(const command_stream& stream, E& e) {
    execute_commands(stream, 0, stream.command_bytes(), e);
}

/// Re-records every command of `from` (with its blobs) into `to`: a replay through the dispatcher.
void replay(const command_stream& from, command_stream& to);
/// The same for the commands whose headers lie in [begin, end) of from's command arena.
void replay(const command_stream& from, std::size_t begin, std::size_t end, command_stream& to);

}  // namespace pace
