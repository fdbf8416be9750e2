// gpu_cull_layout.h's blocks as C++ sees them: the types its field lists name, then the structs.
#pragma once

#include <cstddef>
#include <cstdint>

#include "pace/base/math.hpp"
#include "pace/frame/instance_arrays.h"
#include "pace/frame/lod.hpp"
#include "pace/stream/indirect.hpp"

#define PACE_GLSL_UINT std::uint32_t
#define PACE_GLSL_VEC4 glm::vec4
#define PACE_GLSL_UVEC4 glm::uvec4
#define PACE_GLSL_MAT4 glm::mat4
#include "gpu_cull_layout.h"

namespace pace {

// glm's types are 4-byte aligned, so the fields lie where std430 puts them if every vector and
// matrix starts on 16 bytes.
struct cull_params {
    PACE_CULL_PARAMS_FIELDS
};
static_assert(offsetof(cull_params, thresholds) % 16 == 0 && offsetof(cull_params, count) % 16 == 0 &&
              offsetof(cull_params, view_projection) % 16 == 0 && offsetof(cull_params, pyramid) % 16 == 0);
static_assert(PACE_CULL_MAX_LEVELS == max_lod_levels);
struct cull_counters {
    PACE_CULL_COUNTER_FIELDS
};
static_assert(sizeof(cull_counters) == 4 * PACE_CULL_COUNTER_WORDS && sizeof(cull_counters) <= PACE_CULL_COUNTERS_BYTES);
struct sort_totals {
    PACE_SORT_TOTALS_FIELDS
};
static_assert(sizeof(sort_totals) == 4 * PACE_SORT_TOTALS_WORDS && PACE_CULL_SORT_AT + sizeof(sort_totals) <= PACE_CULL_DRAWS_AT);
static_assert(PACE_CULL_SORT_AT % storage_offset_alignment == 0);

}  // namespace pace
