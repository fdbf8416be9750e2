/// \file
/// The key stage's entries of an instance set's in-order levels, sixteen instances a step where
/// the processor has AVX-512F: the visible instances of a block compacted by the vector
/// compress instructions into their sources and their places in the set's one or two in-order
/// groups, as the one-at-a-time loop writes them. A block with an instance of a depth-sorted
/// level is left to that loop.
#pragma once

#include <cstddef>
#include <cstdint>

namespace pace {

/// Per (level, variant) number (level_pick.hpp), for the first sixteen.
struct in_order_table {
    std::uint64_t source[16] = {};  ///< an entry's source word but for its instance index << 2
    std::uint32_t group[16] = {};   ///< 0 or 1: its in-order group; 2: a depth-sorted level's
};

/// Whether key_sixteen can run here (the processor has AVX-512F).
bool has_key_sixteen();

/// Instances [first, first + 16) with mask[i] set, every one of whose combination[i] is below
/// sixteen: where none is of a depth-sorted level, writes each visible one's source at
/// sources[v] (v counting up from the one given) and v at *next[g] for its group g (each next
/// moving on), and returns true; else writes nothing and returns false. Needs has_key_sixteen().
bool key_sixteen(const in_order_table& table, const std::uint8_t* mask, const std::uint16_t* combination,
                 std::size_t first, std::uint64_t* sources, std::size_t& v, std::uint32_t*& next0, std::uint32_t*& next1);

}  // namespace pace
