#version 450
// GPU culling of an instance set for one render pass (frame/include/pace/frame/gpu_culling.hpp), in
// the stages of this program (the stage read from slot 0) around a radix sort (gpu_sort.comp):
//   0 classify: each instance's sphere against the frustum, its LOD level (with the hysteresis
//     of the level it drew last), its job group and its depth; per workgroup, how many it kept;
//   1 scan: one workgroup turns those counts into where each workgroup's kept instances go;
//   2 compact: each kept instance's sort key (group, then depth) and index, in index order;
//   (the sort: by key, ties in index order, so by group, depth and index: the CPU's draw order)
//   3 arguments: one workgroup writes each job's indirect draw from its group's range;
//   4 gather: each sorted instance's record, built from the set's arrays.
// With occlusion culling (PACE_CULL_FLAG_OCCLUSION) a frame culls in two phases around the pass's depth pyramid
// (gpu_depth_pyramid.comp): classify keeps only the instances visible in the previous frame
// (compact takes those, and the pass draws them: the early draws); then
//   5 occlusion: every instance in the frustum tested by its bounds against the pyramid of what the
//     early draws left: visible next frame if not hidden, drawn now (late) if visible and not drawn
//     early; per workgroup, how many are late;
//   6 compact the late ones, sorted and gathered as before for the late draws.
// An instance hidden behind the pyramid's farthest depth over its bounds is behind everything
// drawn there, and later draws only bring depth nearer: it would not have reached a pixel, so the
// image is the one without occlusion culling.
// No invocation loops more than a few thousand times: llvmpipe ends every loop of a shader once
// their iterations add up to 65535, silently.
// Every value the CPU path also computes (render_queue.cpp, instance_record.hpp, sort_key.hpp)
// is computed in the same order with no fused operations (precise), so both keep, order and
// build the same instances.
#include "pace.glsl"
#include "instance_arrays.h"
#include "gpu_cull_layout.h"
layout(local_size_x = 64) in;

PACE_STORAGE(0) readonly buffer stage_block { uint stage; } stage_;
// The parameters (gpu_cull_layout.h), then the tables.
PACE_STORAGE(1) readonly buffer cull_params {
    PACE_CULL_PARAMS_FIELDS
    uint tables[];
} params;
PACE_STORAGE(2) readonly buffer set_state { uint words[]; } state;
// Per instance (capacity words each): its group this frame << 8 | the level it drew last (0xff:
// none yet), which lasts from frame to frame; its sort key; then per workgroup, its kept count
// (capacity / 64 words); then per instance its visibility (occlusion culling): 1 visible in the
// frame before (lasts from frame to frame), 2 drawn early, 4 drawn late.
PACE_STORAGE(3) buffer cull_scratch { uint words[]; } scratch;
// The kept instances' keys, then (capacity words on) their indices: sorted in place.
PACE_STORAGE(4) buffer sort_pairs { uint words[]; } sorted;
// The counters, the sort's totals and the draws' arguments, each where gpu_cull_layout.h puts it.
struct draw_record { uint index_count, instance_count, first_index; int base_vertex; uint first_instance; };
PACE_STORAGE(5) buffer cull_totals {
    PACE_CULL_COUNTER_FIELDS
    uint to_sort_totals[PACE_CULL_SORT_AT / 4u - PACE_CULL_COUNTER_WORDS];
    PACE_SORT_TOTALS_FIELDS
    uint to_draws[(PACE_CULL_DRAWS_AT - PACE_CULL_SORT_AT) / 4u - PACE_SORT_TOTALS_WORDS];
    draw_record draws[];  // each job's indirect draw
} totals;
// The records drawn, PACE_INSTANCE_STRIDE bytes each, laid out as instance_layout.h says.
PACE_STORAGE(7) writeonly buffer instance_records { uint words[]; } out_;
// The depth pyramid: level 0 the pass's depth (copy_depth), each level above the farthest of the
// 2x2 texels below it (clipped at odd edges), so a texel holds the farthest depth of the pixels it covers.
PACE_STORAGE(6) readonly buffer depth_pyramid { float depths[]; } pyramid;

shared uint level_counts[PACE_CULL_MAX_LEVELS];
shared uint kept;
shared uint culled;
shared uint occluded_count;
shared uint kept_before[64];
shared uint lane_sums[64];

float word_float(uint at) { return uintBitsToFloat(state.words[at]); }
vec3 position_of(uint i) {
    const uint at = params.position_at + 3u * i;
    return vec3(word_float(at), word_float(at + 1u), word_float(at + 2u));
}
vec4 rotation_of(uint i) {  // x, y, z, w (glm's order)
    const uint at = params.rotation_at + 4u * i;
    return vec4(word_float(at), word_float(at + 1u), word_float(at + 2u), word_float(at + 3u));
}
float threshold(uint level) { return params.thresholds[level / 4u][level % 4u]; }

// lod_thresholds::select.
uint select_level(precise float pixels, uint previous) {
    const uint count = params.levels;
    const float h = params.lod.z;
    uint level = 0u;
    if (previous >= count) {
        while (level + 1u < count && pixels < threshold(level)) ++level;
        return level;
    }
    level = previous;
    precise float up = 0.0, down = 0.0;
    while (level > 0u) {
        up = threshold(level - 1u) * (1.0 + h);
        if (pixels < up) break;
        --level;
    }
    while (level + 1u < count) {
        down = threshold(level) * (1.0 - h);
        if (!(pixels < down)) break;
        ++level;
    }
    return level;
}

// glm's cross product, term by term.
vec3 cross_of(precise vec3 a, precise vec3 b) {
    precise vec3 c = vec3(a.y * b.z - b.y * a.z, a.z * b.x - b.z * a.x, a.x * b.y - b.x * a.y);
    return c;
}

// sort_key::quantize_depth, exactly as the CPU computes it in double: round(clamp(x, 0, 1) *
// 0xffffff). With x = m * 2^-s (m its 24-bit significand, s >= 23 as x <= 1) that is
// (m * 0xffffff + 2^(s-1)) >> s, a 48-bit product.
uint quantize_depth(float x) {
    const uint bits = floatBitsToUint(clamp(x, 0.0, 1.0));
    const uint e = bits >> 23;
    if (e == 0u) return 0u;  // zero, and values too small to round up
    const uint s = 150u - e;
    if (s >= 49u) return 0u;
    uint hi, lo, carry;
    umulExtended((bits & 0x7fffffu) | 0x800000u, 0xffffffu, hi, lo);
    if (s - 1u >= 32u) {
        hi += 1u << (s - 33u);
    } else {
        lo = uaddCarry(lo, 1u << (s - 1u), carry);
        hi += carry;
    }
    return s >= 32u ? hi >> (s - 32u) : (lo >> s) | (hi << (32u - s));
}

bool from_list() { return (params.flags & PACE_CULL_FLAG_LIST) != 0u; }

// render_queue's sphere of instance i: p + q * (centre * s), radius * s (glm's quaternion
// rotation); a list's transform's, as the list holds it.
vec4 sphere_of(uint i) {
    if (from_list()) {
        const uint at = params.list_spheres_at + i, n = params.count;
        return vec4(word_float(at), word_float(at + n), word_float(at + 2u * n), word_float(at + 3u * n));
    }
    const float s = uintBitsToFloat(state.words[params.scale_at + i]);
    const vec4 q = rotation_of(i);
    precise vec3 v = params.bounds.xyz * s;
    precise vec3 uv = cross_of(q.xyz, v);
    precise vec3 uuv = cross_of(q.xyz, uv);
    precise vec3 c = position_of(i) + (v + ((uv * q.w) + uuv) * 2.0);
    precise float r = params.bounds.w * s;
    return vec4(c, r);
}

uint workgroup_count_at(uint w) { return 2u * params.capacity + w; }
uint visibility_at(uint i) { return 2u * params.capacity + (params.capacity + 63u) / 64u + i; }
bool occlusion() { return (params.flags & PACE_CULL_FLAG_OCCLUSION) != 0u; }

void classify() {
    const uint l = gl_LocalInvocationIndex, i = gl_GlobalInvocationID.x, w = gl_WorkGroupID.x;
    if (l < PACE_CULL_MAX_LEVELS) level_counts[l] = 0u;
    if (l == 0u) kept = 0u, culled = 0u;
    barrier();
    if (i < params.count) {
        const uint previous = scratch.words[i] & 0xffu;
        const vec4 sphere = sphere_of(i);
        precise vec3 c = sphere.xyz;
        precise float r = sphere.w;
        bool inside = true;
        for (uint k = 0u; k < 6u; ++k) {
            precise float d = params.planes[k].x * c.x + params.planes[k].y * c.y + params.planes[k].z * c.z + params.planes[k].w;
            inside = inside && d >= -r;
        }
        uint word = PACE_CULL_NO_GROUP << 8 | previous;
        if (inside) {
            precise vec3 e = c - params.eye.xyz;
            precise float distance = sqrt(e.x * e.x + e.y * e.y + e.z * e.z);
            precise float depth = distance * params.lod.w;
            uint level = 0u;
            if ((params.flags & PACE_CULL_FLAG_LOD) != 0u) {
                precise float pixels = r * params.lod.x / (params.lod.y > 0.5 ? max(distance, 1e-6) : 1.0);
                level = select_level(pixels, previous);
            }
            uint g;
            if (from_list()) {
                g = state.words[params.list_groups_at + i];
            } else {
                const uint variant = min((state.words[params.variant_at + i / 4u] >> (8u * (i % 4u))) & 0xffu,
                                         params.variants - 1u);
                g = params.tables[params.group_of_at + level * params.variants + variant];
            }
            word = g << 8 | level;
            scratch.words[params.capacity + i] = g << 24 | quantize_depth(depth);
            atomicAdd(level_counts[level], 1u);
        } else {
            atomicAdd(culled, 1u);
        }
        scratch.words[i] = word;
        // Kept: every instance in the frustum, or with occlusion culling those visible before.
        bool keep = inside;
        if (occlusion()) {
            const uint seen = scratch.words[visibility_at(i)] & 1u;
            keep = inside && seen != 0u;
            scratch.words[visibility_at(i)] = seen | (keep ? 2u : 0u);
        }
        if (keep) atomicAdd(kept, 1u);
    }
    barrier();
    if (l == 0u) scratch.words[workgroup_count_at(w)] = kept;
    if (l < PACE_CULL_MAX_LEVELS && level_counts[l] != 0u) atomicAdd(totals.level_counts[l], level_counts[l]);
    if (l == 0u && culled != 0u) atomicAdd(totals.culled, culled);
}

void scan() {
    // Lane l takes a run of workgroups, then adds the lanes' before it.
    const uint l = gl_LocalInvocationIndex, run = (params.count + 63u) / 64u, per_lane = (run + 63u) / 64u;
    const uint first = min(l * per_lane, run), last = min(first + per_lane, run);
    uint sum = 0u;
    for (uint w = first; w < last; ++w) {
        const uint n = scratch.words[workgroup_count_at(w)];
        scratch.words[workgroup_count_at(w)] = sum;
        sum += n;
    }
    lane_sums[l] = sum;
    barrier();
    uint before = 0u;
    for (uint k = 0u; k < l; ++k) before += lane_sums[k];
    for (uint w = first; w < last; ++w) scratch.words[workgroup_count_at(w)] += before;
    if (l == 63u) {
        totals.count = before + sum;
        totals.values_at = params.capacity;
        totals.workgroups = run;
    }
}

// The kept instances: in the frustum; with occlusion culling, those with visibility bit `drawn`.
void compact(uint drawn) {
    const uint l = gl_LocalInvocationIndex, i = gl_GlobalInvocationID.x, w = gl_WorkGroupID.x;
    bool keep = i < params.count && (scratch.words[i] >> 8) != PACE_CULL_NO_GROUP;
    if (keep && occlusion()) keep = (scratch.words[visibility_at(i)] & drawn) != 0u;
    kept_before[l] = keep ? 1u : 0u;
    barrier();
    if (!keep) return;
    uint at = scratch.words[workgroup_count_at(w)];
    for (uint k = 0u; k < l; ++k) at += kept_before[k];
    sorted.words[at] = scratch.words[params.capacity + i];
    sorted.words[params.capacity + at] = i;
}

void write_arguments() {
    for (uint d = gl_LocalInvocationIndex; d < params.draws; d += 64u) {
        const uint at = params.draw_table_at + 4u * d;
        const uint g = params.tables[at];
        totals.draws[d] = draw_record(params.tables[at + 1u], totals.first[g + 1u] - totals.first[g],
                                         params.tables[at + 2u], int(params.tables[at + 3u]), totals.first[g]);
    }
}

// pack_clips: clip, blend clip, the blend rounded half away from zero to unorm8.
uint clips_of(uint i) {
    const uint at = params.animation_at + 4u * i;
    const uint clips = state.words[at];
    precise float blend = clamp(uintBitsToFloat(state.words[at + 1u]), 0.0, 1.0) * 255.0;
    uint b = uint(blend);
    if (blend - float(b) >= 0.5) ++b;
    return (clips & 0xfffu) | ((clips >> 16) & 0xfffu) << 12 | b << 24;
}

// Record k's words, as instance_layout.h lays them out.
void write_record(uint k, vec4 rows[3], uint tint, uint clips, float start, float speed) {
    const uint at = k * (PACE_INSTANCE_STRIDE / 4u);
    for (uint r = 0u; r < 3u; ++r)
        for (uint c = 0u; c < 4u; ++c) out_.words[at + PACE_INSTANCE_ROWS_OFFSET / 4u + 4u * r + c] = floatBitsToUint(rows[r][c]);
    out_.words[at + PACE_INSTANCE_TINT_OFFSET / 4u] = tint;
    out_.words[at + PACE_INSTANCE_CLIPS_OFFSET / 4u] = clips;
    out_.words[at + PACE_INSTANCE_TIME_OFFSET / 4u] = floatBitsToUint(start);
    out_.words[at + PACE_INSTANCE_TIME_OFFSET / 4u + 1u] = floatBitsToUint(speed);
}

void gather() {
    const uint k = gl_GlobalInvocationID.x;
    if (k >= totals.count) return;
    const uint i = sorted.words[params.capacity + k];
    const uint word = scratch.words[i];
    if (from_list()) {  // the list's record as it is
        const uint from = params.list_records_at + (PACE_INSTANCE_STRIDE / 4u) * i, to = k * (PACE_INSTANCE_STRIDE / 4u);
        for (uint w = 0u; w < PACE_INSTANCE_STRIDE / 4u; ++w) out_.words[to + w] = state.words[from + w];
        return;
    }
    // make_instance_record: glm's mat3_cast(q) * scale, row by row, and the position.
    const vec4 q = rotation_of(i);
    const float s = uintBitsToFloat(state.words[params.scale_at + i]);
    precise float xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z, xz = q.x * q.z, xy = q.x * q.y, yz = q.y * q.z;
    precise float wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
    precise vec3 c0 = vec3(1.0 - 2.0 * (yy + zz), 2.0 * (xy + wz), 2.0 * (xz - wy)) * s;
    precise vec3 c1 = vec3(2.0 * (xy - wz), 1.0 - 2.0 * (xx + zz), 2.0 * (yz + wx)) * s;
    precise vec3 c2 = vec3(2.0 * (xz + wy), 2.0 * (yz - wx), 1.0 - 2.0 * (xx + yy)) * s;
    const vec3 p = position_of(i);
    const uint level = word & 0xffu;
    const uint tint = (params.flags & PACE_CULL_FLAG_SHOW_LEVELS) != 0u ? params.level_colors[level] : state.words[params.tint_at + i];
    const uint a = params.animation_at + 4u * i;
    write_record(k, vec4[3](vec4(c0.x, c1.x, c2.x, p.x), vec4(c0.y, c1.y, c2.y, p.y), vec4(c0.z, c1.z, c2.z, p.z)), tint,
                 clips_of(i), uintBitsToFloat(state.words[a + 2u]), uintBitsToFloat(state.words[a + 3u]));
}

float pyramid_depth(uint level, uint x, uint y) {
    const uvec4 l = params.pyramid[level];
    return pyramid.depths[l.x + y * l.y + x];
}

// Whether the sphere (c, r) lies behind the pyramid's farthest depth over the pixels it covers:
// the corners of its bounding cube projected (a cube behind the near plane is not tested), the
// rectangle of pixels they span grown by one, the pyramid level where it spans two texels.
bool hidden(vec4 sphere) {
    const vec3 c = sphere.xyz;
    const float r = sphere.w;
    vec2 lo = vec2(1.0e30), hi = vec2(-1.0e30);
    float nearest = 1.0;
    for (uint k = 0u; k < 8u; ++k) {
        const vec3 corner = c + vec3((k & 1u) != 0u ? r : -r, (k & 2u) != 0u ? r : -r, (k & 4u) != 0u ? r : -r);
        const vec4 q = pace_mul(params.view_projection, vec4(corner, 1.0));
        if (!(q.w > 1.0e-6) || q.z < 0.0) return false;
        const vec3 n = q.xyz / q.w;
        lo = min(lo, n.xy);
        hi = max(hi, n.xy);
        nearest = min(nearest, n.z);
    }
    const uvec4 base = params.pyramid[0];
    const vec2 size = vec2(base.yz);
    // Memory row 0 is clip y = -1 on both APIs (copy_depth).
    const vec2 from = clamp(floor((lo * 0.5 + 0.5) * size) - 1.0, vec2(0.0), size - 1.0);
    const vec2 to = clamp(floor((hi * 0.5 + 0.5) * size) + 1.0, vec2(0.0), size - 1.0);
    const uvec2 a = uvec2(from), b = uvec2(to);
    uint level = 0u;
    while (level + 1u < base.w && (((b.x >> level) - (a.x >> level)) > 1u || ((b.y >> level) - (a.y >> level)) > 1u)) ++level;
    const uvec2 a_l = a >> level, b_l = b >> level;
    const float farthest = max(max(pyramid_depth(level, a_l.x, a_l.y), pyramid_depth(level, b_l.x, a_l.y)),
                               max(pyramid_depth(level, a_l.x, b_l.y), pyramid_depth(level, b_l.x, b_l.y)));
    // A margin of 64 steps of float at depth 1 for the rasterizer's rounding of the surfaces' depths.
    return nearest > farthest + 4.0e-6;
}

// The late phase's test: which instances in the frustum are hidden, which are visible next frame,
// which are drawn now.
void occlusion_test() {
    const uint l = gl_LocalInvocationIndex, i = gl_GlobalInvocationID.x, w = gl_WorkGroupID.x;
    if (l < PACE_CULL_MAX_LEVELS) level_counts[l] = 0u;
    if (l == 0u) kept = 0u, occluded_count = 0u;
    barrier();
    if (i < params.count) {
        const uint word = scratch.words[i];
        const uint was = scratch.words[visibility_at(i)];
        uint now = 0u;
        if ((word >> 8) != PACE_CULL_NO_GROUP) {
            const bool early = (was & 2u) != 0u;
            if (!hidden(sphere_of(i))) {
                now = early ? 3u : 5u;
                if (!early) atomicAdd(kept, 1u);
            } else if (!early) {
                now = 0u;
                atomicAdd(occluded_count, 1u);
                atomicAdd(level_counts[word & 0xffu], 1u);  // counted visible by classify: not drawn
            }
        }
        scratch.words[visibility_at(i)] = now;
    }
    barrier();
    if (l == 0u) scratch.words[workgroup_count_at(w)] = kept;
    if (l < PACE_CULL_MAX_LEVELS && level_counts[l] != 0u) atomicAdd(totals.level_counts[l], 0u - level_counts[l]);
    if (l == 0u && occluded_count != 0u) atomicAdd(totals.occluded, occluded_count);
}

void main() {
    switch (stage_.stage) {
        case PACE_CULL_CLASSIFY: classify(); break;
        case PACE_CULL_SCAN: scan(); break;
        case PACE_CULL_COMPACT: compact(2u); break;
        case PACE_CULL_ARGUMENTS: write_arguments(); break;
        case PACE_CULL_GATHER: gather(); break;
        case PACE_CULL_OCCLUSION_TEST: occlusion_test(); break;
        default: compact(4u); break;
    }
}
