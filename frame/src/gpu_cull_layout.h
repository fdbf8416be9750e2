/* The blocks GPU culling shares with its shaders (gpu_culling.cpp; shaders/gpu_cull.comp and
 * gpu_sort.comp, into which the build splices this file): defined once, read by both languages.
 * Each block's fields are a macro over the PACE_GLSL_* types (C++: glm's and std::uint32_t); the
 * C++ side checks the std430 offsets the shader sees (gpu_cull_blocks.hpp's static_asserts).
 */
#ifndef PACE_GPU_CULL_LAYOUT_H
#define PACE_GPU_CULL_LAYOUT_H

/* C++ reads this file through gpu_cull_blocks.hpp, which defines the types first (and which
 * holds no #include a shader could meet). */
#ifndef __cplusplus
#define PACE_GLSL_UINT uint
#define PACE_GLSL_VEC4 vec4
#define PACE_GLSL_UVEC4 uvec4
#define PACE_GLSL_MAT4 mat4
#endif

#define PACE_CULL_MAX_LEVELS 8u       /* max_lod_levels */
#define PACE_CULL_PYRAMID_LEVELS 16u  /* the depth pyramid's levels, at most */
#define PACE_CULL_NO_GROUP 0xffffffu  /* a scratch word's group: culled */

/* The stages of gpu_cull.comp, one word each in the stage buffer (slot 0). */
#define PACE_CULL_CLASSIFY 0u
#define PACE_CULL_SCAN 1u
#define PACE_CULL_COMPACT 2u
#define PACE_CULL_ARGUMENTS 3u
#define PACE_CULL_GATHER 4u
#define PACE_CULL_OCCLUSION_TEST 5u
#define PACE_CULL_COMPACT_LATE 6u
#define PACE_CULL_STAGES 7u

/* cull_params' flags. */
#define PACE_CULL_FLAG_LOD 1u          /* levels chosen by projected size */
#define PACE_CULL_FLAG_SHOW_LEVELS 2u  /* tints replaced by the level's colour */
#define PACE_CULL_FLAG_OCCLUSION 4u    /* two phases around the depth pyramid */
#define PACE_CULL_FLAG_LIST 8u         /* the source is a submission list, not a set */

/* cull_params (slot 1), before its tables of words: the pass's view, the set's model, counts,
 * flags and where things are. A set's arrays are at name_at (words into the state, slot 2), one
 * per array of instance_arrays.h; a list's records (16 words each), its spheres' x (y, z and r
 * count words on) and its transforms' groups at the list_*_at words; the tables (group_of_at:
 * group per level * variants + variant; draw_table_at: per draw its group, index count, first
 * index and base vertex) at words into `tables`. */
#define PACE_CULL_ARRAY_AT(name, plural, bytes) PACE_GLSL_UINT name##_at;
#define PACE_CULL_PARAMS_FIELDS                                                                   \
    PACE_GLSL_VEC4 planes[6]; /* normal, d: inside where dot(normal, c) + d >= -r */              \
    PACE_GLSL_VEC4 eye;       /* the camera's position */                                         \
    PACE_GLSL_VEC4 bounds;    /* the model's sphere: centre, radius */                            \
    PACE_GLSL_VEC4 lod;       /* pixels per unit of radius, perspective, hysteresis, 1 / far */   \
    PACE_GLSL_VEC4 thresholds[PACE_CULL_MAX_LEVELS / 4u]; /* min_pixels of the levels */          \
    PACE_GLSL_UINT count, groups, variants, levels;                                               \
    PACE_GLSL_UINT draws, flags, capacity, group_of_at; /* capacity: the scratch's */             \
    PACE_GLSL_UINT draw_table_at, list_records_at, list_spheres_at, list_groups_at;               \
    PACE_GLSL_UINT level_colors[PACE_CULL_MAX_LEVELS];                                            \
    PACE_GLSL_MAT4 view_projection; /* the pass's camera, for the occlusion test */               \
    PACE_GLSL_UVEC4 pyramid[PACE_CULL_PYRAMID_LEVELS]; /* per level: word, width, height; [0].w: levels */ \
    PACE_INSTANCE_ARRAYS(PACE_CULL_ARRAY_AT)

/* cull_totals (slot 5): the counters, of which the CPU reads back PACE_CULL_COUNTERS_BYTES; at
 * PACE_CULL_SORT_AT the radix sort's totals (gpu_sort.comp binds them there as its sort_totals);
 * at PACE_CULL_DRAWS_AT the draws' indirect arguments, one draw_indexed_arguments each. */
#define PACE_CULL_COUNTER_FIELDS                                                                  \
    PACE_GLSL_UINT level_counts[PACE_CULL_MAX_LEVELS];                                            \
    PACE_GLSL_UINT culled;                                                                        \
    PACE_GLSL_UINT occluded; /* in the frustum, hidden, not drawn */
#define PACE_CULL_COUNTER_WORDS 10u
#define PACE_CULL_COUNTERS_BYTES 64u
#define PACE_CULL_SORT_AT 256u
#define PACE_SORT_DIGITS 256u
/* The kept instances, the word where their indices start, the workgroups run (gpu_cull.comp's
 * scan writes them); where each digit's (after the sort: each group's) instances start, the last
 * the count; each digit's total. */
#define PACE_SORT_TOTALS_FIELDS                                                                   \
    PACE_GLSL_UINT count, values_at, workgroups;                                                  \
    PACE_GLSL_UINT first[PACE_SORT_DIGITS + 1u];                                                  \
    PACE_GLSL_UINT sums[PACE_SORT_DIGITS];
#define PACE_SORT_TOTALS_WORDS (3u + 2u * PACE_SORT_DIGITS + 1u)
#define PACE_CULL_DRAWS_AT 2560u

#endif
