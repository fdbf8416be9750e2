/// \file
/// The command structs, generated from command_list.inc: plain data a backend executes.
/// Fill them with designated initialisers; zero means "default" for every field.
#pragma once

#include <cstdint>
#include <string_view>
#include <type_traits>

#include "pace/base/math.hpp"
#include "pace/base/resource_handles.hpp"

namespace pace {

/// A byte range in a command stream's data arena.
struct blob {
    std::uint64_t offset = 0;  ///< bytes from the arena's start
    std::uint64_t size = 0;  ///< bytes
};

inline constexpr std::uint32_t clear_color_bit = 1u << 0;  ///< begin_pass's clear_flags: clear the colour.
inline constexpr std::uint32_t clear_depth_bit = 1u << 1;  ///< begin_pass's clear_flags: clear the depth.

/// Where in a frame a command may appear: command_list.inc's second column. The validating
/// layer checks it for every command, and a backend that records passes apart from the frame
/// (Vulkan's draw ranges) routes by it.
enum class command_scope : std::uint8_t {
    opens_pass,      ///< begin_pass: outside a pass
    closes_pass,     ///< end_pass: inside one
    between_passes,  ///< compute work, copies, barriers and updates of what passes read
    in_pass,         ///< viewport, binds and draws: inside a pass, draw ranges included
    anywhere,        ///< inside or outside passes, draw ranges included (bindings both scopes use)
    outside_ranges,  ///< inside or outside passes, but not inside a draw range
};

/// Whether a command of this scope may lie inside a draw range (command_list.inc's begin_range:
/// a backend may record a range apart, so it holds only what a pass's recorder records).
constexpr bool in_ranges(command_scope s) { return s == command_scope::in_pass || s == command_scope::anywhere; }

#include "pace/stream/command_list.inc"

/// The commands, in command_list.inc's order.
enum class command_type : std::uint16_t {
#define PACE_COMMAND_ENUM(name, scope) name,
    PACE_COMMAND_LIST(PACE_COMMAND_ENUM)
#undef PACE_COMMAND_ENUM
    count
};

/// Commands in the list.
inline constexpr std::size_t command_type_count = static_cast<std::size_t>(command_type::count);

/// The command's name, as its text form spells it.
std::string_view to_string(command_type type);

/// The scope a command of this type may appear in.
constexpr command_scope scope_of(command_type type) {
    switch (type) {
#define PACE_COMMAND_SCOPE(name, scope) \
    case command_type::name: return command_scope::scope;
        PACE_COMMAND_LIST(PACE_COMMAND_SCOPE)
#undef PACE_COMMAND_SCOPE
        case command_type::count: break;
    }
    return command_scope::anywhere;
}

#define PACE_DECLARE_FIELD(type, field) type field{};
#define PACE_COMMAND_STRUCT(name, where)                                     \
    struct name##_cmd {                                                      \
        static constexpr command_type type = command_type::name;            \
        static constexpr command_scope scope = command_scope::where;        \
        PACE_FIELDS_##name(PACE_DECLARE_FIELD)                               \
    };
PACE_COMMAND_LIST(PACE_COMMAND_STRUCT)
#undef PACE_COMMAND_STRUCT
#undef PACE_DECLARE_FIELD

/// Calls v(field_name, field_value) for each field of a command, in declaration order.
#define PACE_VISIT_FIELD(type, field) v(#field, c.field);
#define PACE_COMMAND_VISIT(name, scope)                                            \
    template <class C, class V>                                              \
        requires std::is_same_v<std::remove_const_t<C>, name##_cmd>          \
    void visit_fields(C& c, V&& v) {                                         \
        (void)c;                                                             \
        (void)v;                                                             \
        PACE_FIELDS_##name(PACE_VISIT_FIELD)                                 \
    }
PACE_COMMAND_LIST(PACE_COMMAND_VISIT)
#undef PACE_COMMAND_VISIT
#undef PACE_VISIT_FIELD

}  // namespace pace
