#version 450
// GPU culling of an instance set for one render pass (core/include/pace/gpu_culling.hpp), in
// three dispatches of this program, the stage read from slot 0:
//   0 classify: each instance's sphere against the frustum, its LOD level (with the hysteresis
//     of the level it drew last), its job group; per workgroup, how many of each group it kept.
//   1 scan: one workgroup turns those counts into where each workgroup's instances of each
//     group go (groups one after another, workgroups in order) and writes the indirect draws.
//   2 scatter: each kept instance's record, built from the set's arrays, written at its place:
//     after the earlier workgroups' and the earlier invocations' of its group, so every draw
//     lists its instances in index order whatever order the GPU ran them in.
// Every value the CPU path also computes (render_queue.cpp, instance_record.hpp) is computed in
// the same order with no fused operations (precise), so both keep and build the same instances.
#include "pace.glsl"
layout(local_size_x = 64) in;

#define NO_GROUP 0xffffffu
#define MAX_GROUPS 256u

PACE_STORAGE(0) readonly buffer stage_block { uint stage; } stage_;
PACE_STORAGE(1) readonly buffer cull_params {
    vec4 planes[6];         // normal, d: inside where dot(normal, c) + d >= -r
    vec4 eye;               // the camera's position
    vec4 bounds;            // the model's sphere: centre, radius
    vec4 lod;               // pixels per unit of radius (x), perspective (y), hysteresis (z)
    vec4 thresholds[2];     // min_pixels of the levels
    uint count, groups, variants, levels;
    uint draws, flags, pad0, pad1;  // flags: 1 LOD on, 2 show levels
    uint positions_at, rotations_at, scales_at, tints_at;  // word offsets into the state
    uint variants_at, animations_at, group_of_at, draw_table_at;  // ... and into tables
    uint level_colors[8];
    uint tables[];  // group_of[level * variants + variant]; per draw: group, index count, first index, base vertex
} params;
PACE_STORAGE(2) readonly buffer set_state { uint words[]; } state;
// Per instance: its group this frame << 8 | the level it drew last (0xff: none yet).
PACE_STORAGE(3) buffer instance_classes { uint of[]; } classes;
PACE_STORAGE(4) buffer workgroup_counts { uint counts[]; } workgroups;  // [workgroup * groups + group]
// Counters (per level, then culled), then per group its total and its first instance.
PACE_STORAGE(5) buffer group_totals { uint level_counts[8]; uint culled; uint pad[7]; uint values[]; } totals;
struct draw_record { uint index_count, instance_count, first_index; int base_vertex; uint first_instance; };
PACE_STORAGE(6) writeonly buffer draw_arguments { draw_record draws[]; } arguments;
struct instance_record { vec4 rows[3]; uint tint, clips; float start, speed; };
PACE_STORAGE(7) writeonly buffer instance_records { instance_record records[]; } out_;

shared uint group_counts[MAX_GROUPS];
shared uint level_counts[8];
shared uint culled;
shared uint class_of[64];

float word_float(uint at) { return uintBitsToFloat(state.words[at]); }
vec3 position_of(uint i) {
    const uint at = params.positions_at + 3u * i;
    return vec3(word_float(at), word_float(at + 1u), word_float(at + 2u));
}
vec4 rotation_of(uint i) {  // x, y, z, w (glm's order)
    const uint at = params.rotations_at + 4u * i;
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

void classify() {
    const uint l = gl_LocalInvocationIndex, i = gl_GlobalInvocationID.x, w = gl_WorkGroupID.x;
    const uint groups = params.groups;
    for (uint g = l; g < groups; g += 64u) group_counts[g] = 0u;
    if (l < 8u) level_counts[l] = 0u;
    if (l == 0u) culled = 0u;
    barrier();
    if (i < params.count) {
        const uint previous = classes.of[i] & 0xffu;
        // render_queue's sphere: p + q * (centre * s), radius * s (glm's quaternion rotation).
        const float s = uintBitsToFloat(state.words[params.scales_at + i]);
        const vec4 q = rotation_of(i);
        precise vec3 v = params.bounds.xyz * s;
        precise vec3 uv = cross_of(q.xyz, v);
        precise vec3 uuv = cross_of(q.xyz, uv);
        precise vec3 c = position_of(i) + (v + ((uv * q.w) + uuv) * 2.0);
        precise float r = params.bounds.w * s;
        bool inside = true;
        for (uint k = 0u; k < 6u; ++k) {
            precise float d = params.planes[k].x * c.x + params.planes[k].y * c.y + params.planes[k].z * c.z + params.planes[k].w;
            inside = inside && d >= -r;
        }
        uint word = NO_GROUP << 8 | previous;
        if (inside) {
            uint level = 0u;
            if ((params.flags & 1u) != 0u) {
                precise vec3 e = c - params.eye.xyz;
                precise float distance = sqrt(e.x * e.x + e.y * e.y + e.z * e.z);
                precise float pixels = r * params.lod.x / (params.lod.y > 0.5 ? max(distance, 1e-6) : 1.0);
                level = select_level(pixels, previous);
            }
            const uint variant = min((state.words[params.variants_at + i / 4u] >> (8u * (i % 4u))) & 0xffu,
                                     params.variants - 1u);
            const uint g = params.tables[params.group_of_at + level * params.variants + variant];
            word = g << 8 | level;
            atomicAdd(group_counts[g], 1u);
            atomicAdd(level_counts[level], 1u);
        } else {
            atomicAdd(culled, 1u);
        }
        classes.of[i] = word;
    }
    barrier();
    for (uint g = l; g < groups; g += 64u) workgroups.counts[w * groups + g] = group_counts[g];
    if (l < 8u && level_counts[l] != 0u) atomicAdd(totals.level_counts[l], level_counts[l]);
    if (l == 0u && culled != 0u) atomicAdd(totals.culled, culled);
}

void scan() {
    const uint l = gl_LocalInvocationIndex, groups = params.groups;
    const uint workgroups_run = (params.count + 63u) / 64u;
    for (uint g = l; g < groups; g += 64u) {
        uint sum = 0u;
        for (uint w = 0u; w < workgroups_run; ++w) {
            const uint n = workgroups.counts[w * groups + g];
            workgroups.counts[w * groups + g] = sum;
            sum += n;
        }
        totals.values[g] = sum;
    }
    memoryBarrierBuffer();
    barrier();
    if (l == 0u) {
        uint first = 0u;
        for (uint g = 0u; g < groups; ++g) {
            totals.values[groups + g] = first;
            first += totals.values[g];
        }
    }
    memoryBarrierBuffer();
    barrier();
    for (uint d = l; d < params.draws; d += 64u) {
        const uint at = params.draw_table_at + 4u * d;
        const uint g = params.tables[at];
        arguments.draws[d] = draw_record(params.tables[at + 1u], totals.values[g], params.tables[at + 2u],
                                         int(params.tables[at + 3u]), totals.values[groups + g]);
    }
}

// pack_clips: clip, blend clip, the blend rounded half away from zero to unorm8.
uint clips_of(uint i) {
    const uint at = params.animations_at + 4u * i;
    const uint clips = state.words[at];
    precise float blend = clamp(uintBitsToFloat(state.words[at + 1u]), 0.0, 1.0) * 255.0;
    uint b = uint(blend);
    if (blend - float(b) >= 0.5) ++b;
    return (clips & 0xfffu) | ((clips >> 16) & 0xfffu) << 12 | b << 24;
}

void scatter() {
    const uint l = gl_LocalInvocationIndex, i = gl_GlobalInvocationID.x, w = gl_WorkGroupID.x;
    const uint word = i < params.count ? classes.of[i] : NO_GROUP << 8;
    const uint g = word >> 8;
    class_of[l] = g;
    barrier();
    if (g == NO_GROUP) return;
    uint before = 0u;
    for (uint k = 0u; k < l; ++k) before += class_of[k] == g ? 1u : 0u;
    const uint at = totals.values[params.groups + g] + workgroups.counts[w * params.groups + g] + before;
    // make_instance_record: glm's mat3_cast(q) * scale, row by row, and the position.
    const vec4 q = rotation_of(i);
    const float s = uintBitsToFloat(state.words[params.scales_at + i]);
    precise float xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z, xz = q.x * q.z, xy = q.x * q.y, yz = q.y * q.z;
    precise float wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
    precise vec3 c0 = vec3(1.0 - 2.0 * (yy + zz), 2.0 * (xy + wz), 2.0 * (xz - wy)) * s;
    precise vec3 c1 = vec3(2.0 * (xy - wz), 1.0 - 2.0 * (xx + zz), 2.0 * (yz + wx)) * s;
    precise vec3 c2 = vec3(2.0 * (xz + wy), 2.0 * (yz - wx), 1.0 - 2.0 * (xx + yy)) * s;
    const vec3 p = position_of(i);
    const uint level = word & 0xffu;
    const uint tint = (params.flags & 2u) != 0u ? params.level_colors[level] : state.words[params.tints_at + i];
    const uint a = params.animations_at + 4u * i;
    out_.records[at] = instance_record(vec4[3](vec4(c0.x, c1.x, c2.x, p.x), vec4(c0.y, c1.y, c2.y, p.y),
                                               vec4(c0.z, c1.z, c2.z, p.z)),
                                       tint, clips_of(i), uintBitsToFloat(state.words[a + 2u]),
                                       uintBitsToFloat(state.words[a + 3u]));
}

void main() {
    if (stage_.stage == 0u)
        classify();
    else if (stage_.stage == 1u)
        scan();
    else
        scatter();
}
