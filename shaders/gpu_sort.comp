#version 450
// One pass of a stable radix sort of (key, value) pairs on eight bits of the key (from `shift`),
// in four dispatches, the stage read from slot 0 (frame/src/gpu_culling.cpp runs it):
//   0 histogram: each workgroup counts its pairs' digits;
//   1 scan: one workgroup per digit turns its counts, workgroups in order, into where each
//     workgroup's pairs of that digit go among the digit's;
//   2 totals: one workgroup turns the digits' totals into where each digit's pairs start;
//   3 scatter: each pair written there, after the earlier invocations' pairs of its digit.
// Stable, so passes from the lowest eight bits up sort by the whole key, ties in input order.
// The pairs are a buffer of keys then values (`values_at` words apart); their count is on the device.
// No invocation loops more than a few thousand times: llvmpipe ends every loop of a shader
// once their iterations add up to 65535, silently.
#include "pace.glsl"
#include "gpu_cull_layout.h"
layout(local_size_x = 64) in;

PACE_STORAGE(0) readonly buffer sort_stage { uint stage, shift; } stage_;
PACE_STORAGE(1) readonly buffer pairs_in { uint words[]; } in_;
PACE_STORAGE(2) writeonly buffer pairs_out { uint words[]; } out_;
PACE_STORAGE(3) buffer digit_counts { uint counts[]; } digits;  // [digit * workgroups + workgroup]
// The count, where values start, the workgroups run (gpu_cull.comp writes them), and the digits
// (gpu_cull_layout.h).
PACE_STORAGE(4) buffer sort_totals { PACE_SORT_TOTALS_FIELDS } totals;

shared uint local_counts[256];
shared uint digit_of[64];
shared uint lane_sums[64];

uint digit(uint key) { return (key >> stage_.shift) & 0xffu; }

void histogram() {
    const uint l = gl_LocalInvocationIndex, i = gl_GlobalInvocationID.x, w = gl_WorkGroupID.x;
    for (uint d = l; d < 256u; d += 64u) local_counts[d] = 0u;
    barrier();
    if (i < totals.count) atomicAdd(local_counts[digit(in_.words[i])], 1u);
    barrier();
    if (w * 64u < totals.count)
        for (uint d = l; d < 256u; d += 64u) digits.counts[d * totals.workgroups + w] = local_counts[d];
}

void scan() {
    // Lane l takes a run of workgroups, then adds the lanes' before it.
    const uint l = gl_LocalInvocationIndex, d = gl_WorkGroupID.x, stride = totals.workgroups;
    const uint run = (totals.count + 63u) / 64u, per_lane = (run + 63u) / 64u;
    const uint first = min(l * per_lane, run), last = min(first + per_lane, run);
    uint sum = 0u;
    for (uint w = first; w < last; ++w) {
        const uint n = digits.counts[d * stride + w];
        digits.counts[d * stride + w] = sum;
        sum += n;
    }
    lane_sums[l] = sum;
    barrier();
    uint before = 0u;
    for (uint k = 0u; k < l; ++k) before += lane_sums[k];
    for (uint w = first; w < last; ++w) digits.counts[d * stride + w] += before;
    if (l == 63u) totals.sums[d] = before + sum;
}

void sum_digits() {
    const uint l = gl_LocalInvocationIndex;
    uint sum = 0u;
    for (uint d = 4u * l; d < 4u * l + 4u; ++d) sum += totals.sums[d];
    lane_sums[l] = sum;
    barrier();
    uint first = 0u;
    for (uint k = 0u; k < l; ++k) first += lane_sums[k];
    for (uint d = 4u * l; d < 4u * l + 4u; ++d) {
        totals.first[d] = first;
        first += totals.sums[d];
    }
    if (l == 0u) totals.first[256] = totals.count;
}

void scatter() {
    const uint l = gl_LocalInvocationIndex, i = gl_GlobalInvocationID.x, w = gl_WorkGroupID.x;
    const bool live = i < totals.count;
    const uint key = live ? in_.words[i] : 0u;
    const uint d = live ? digit(key) : 256u;
    digit_of[l] = d;
    barrier();
    if (!live) return;
    uint before = 0u;
    for (uint k = 0u; k < l; ++k) before += digit_of[k] == d ? 1u : 0u;
    const uint at = totals.first[d] + digits.counts[d * totals.workgroups + w] + before;
    out_.words[at] = key;
    out_.words[totals.values_at + at] = in_.words[totals.values_at + i];
}

void main() {
    switch (stage_.stage) {
        case 0u: histogram(); break;
        case 1u: scan(); break;
        case 2u: sum_digits(); break;
        default: scatter(); break;
    }
}
