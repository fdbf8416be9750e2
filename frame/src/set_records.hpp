/// \file
/// The copy stage's records of an instance set, built from its arrays where they go, four
/// instances a step on SSE2: each record's rows (the rotation's matrix, scaled, and the
/// position), its tint and its animation word, as make_instance_record builds them. The vector
/// path computes every value as the scalar one does, operation for operation (no fused
/// multiply-adds), so both write the same bytes and the frame has the same hash on any machine.
#pragma once

#include <cstddef>
#include <cstdint>

#include "pace/base/math.hpp"
#include "pace/device/instance_record.hpp"

namespace pace {

/// The records of instances index[0, count) of the arrays, one after another from `to`
/// (instance_stride bytes each; `to` needs no alignment).
void write_set_records(const set_record_arrays& a, const std::uint32_t* index, std::size_t count, std::byte* to);
/// The same, one record at a time: the reference the vector path is tested against.
void write_set_records_scalar(const set_record_arrays& a, const std::uint32_t* index, std::size_t count, std::byte* to);
/// One record, its fields stored one by one where they go (a record built in a temporary and
/// copied whole is read back in 16-byte pieces its narrower stores cannot forward to).
void write_set_record(const set_record_arrays& a, std::uint32_t i, std::uint32_t tint, std::byte* to);

}  // namespace pace
