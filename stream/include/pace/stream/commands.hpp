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
    std::uint64_t offset = 0;
    std::uint64_t size = 0;
};

inline constexpr std::uint32_t clear_color_bit = 1u << 0;
inline constexpr std::uint32_t clear_depth_bit = 1u << 1;

#include "pace/stream/command_list.inc"

enum class command_type : std::uint16_t {
#define PACE_COMMAND_ENUM(name) name,
    PACE_COMMAND_LIST(PACE_COMMAND_ENUM)
#undef PACE_COMMAND_ENUM
    count
};

inline constexpr std::size_t command_type_count = static_cast<std::size_t>(command_type::count);

std::string_view to_string(command_type type);

#define PACE_DECLARE_FIELD(type, field) type field{};
#define PACE_COMMAND_STRUCT(name)                                            \
    struct name##_cmd {                                                      \
        static constexpr command_type type = command_type::name;            \
        PACE_FIELDS_##name(PACE_DECLARE_FIELD)                               \
    };
PACE_COMMAND_LIST(PACE_COMMAND_STRUCT)
#undef PACE_COMMAND_STRUCT
#undef PACE_DECLARE_FIELD

/// Calls v(field_name, field_value) for each field of a command, in declaration order.
#define PACE_VISIT_FIELD(type, field) v(#field, c.field);
#define PACE_COMMAND_VISIT(name)                                             \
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
