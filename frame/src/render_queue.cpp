#include "pace/frame/render_queue.hpp"

#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cstddef>
#include <cstring>

#include "bound_state.hpp"
#include "gpu_culling.hpp"
#include "in_order_keys.hpp"
#include "instance_cull.hpp"
#include "level_pick.hpp"
#include "set_records.hpp"
#include "pace/base/byte_mask.hpp"
#include "pace/base/parallel.hpp"
#include "pace/frame/scene_database.hpp"
#include "pace/frame/sort_key.hpp"

namespace pace {

namespace {

// Transforms per culling and keying chunk, and visible instances per copy chunk (small enough
// that a frame's 100k split evenly over the threads). Fixed, not derived from the thread count,
// so chunk boundaries (and results) never vary.
constexpr std::size_t cull_chunk = std::size_t(1) << 14;
constexpr std::size_t copy_chunk = std::size_t(1) << 12;
// The copy's block of a set's instances drawn in its order: the pieces of all its batches (a
// level's variants, each its own batch) in one block are copied one after another, so the set's
// arrays are read from memory once and from the cache by the batches after the first.
constexpr std::size_t copy_block = std::size_t(1) << 12;
static_assert(cull_chunk % copy_block == 0, "a culling chunk is whole blocks");
// The bits of an order word that hold the depth: the visible index below them is the tie-break.
constexpr std::uint64_t depth_bits = std::uint64_t(sort_key::depth_mask) << 32;
constexpr std::uint64_t group_bits = std::uint64_t(0xff) << 56;
constexpr std::uint64_t index_bits = 0xffffffffull;
constexpr std::uint32_t no_group = std::uint32_t(-1);

// Sorts v by `less` with the chosen algorithm; the radix sort is `radix(v, scratch)`, which
// must order as `less` does.
template <class Vector, class Less, class Radix>
void sort_with(sort_algorithm algorithm, Vector& v, Vector& scratch, Less less, Radix radix) {
    switch (algorithm) {
        case sort_algorithm::std_sort: std::sort(v.begin(), v.end(), less); break;
        case sort_algorithm::tbb_sort: tbb::parallel_sort(v.begin(), v.end(), less); break;
        case sort_algorithm::radix:
            scratch.resize(v.size());
            radix(v, scratch);
            break;
    }
}

}  // namespace

void render_queue::begin(std::uint8_t pass, const camera& cam, std::uint8_t contexts, float viewport_height) {
    view_.pass = pass;
    view_.contexts = contexts;
    view_.camera = cam;
    view_.frustum = cam.get_frustum();
    if (view_.cull_columns != glm::vec2(-1.0f, 1.0f)) {
        // Clip x mapped so that the columns span -1 to 1 (x' = scale * (x - centre * w)): the
        // planes of the narrower frustum.
        const float scale = 2.0f / (view_.cull_columns.y - view_.cull_columns.x), centre = 0.5f * (view_.cull_columns.x + view_.cull_columns.y);
        glm::mat4 narrow(1.0f);
        narrow[0][0] = scale;
        narrow[3][0] = -scale * centre;
        view_.frustum = frustum::from_matrix(narrow * cam.view_projection());
    }
    // NDC y = projection[1][1] * y (over the distance, in perspective): a sphere of radius r
    // covers r * projection[1][1] * height pixels of diameter (/ distance).
    view_.lod_scale = cam.projection()[1][1] * viewport_height;
    view_.perspective = cam.projection()[3][3] == 0.0f;
    gpu_sources_.clear();
    lists_.clear();  // tables_.of_list keeps its vectors: each list's is rewritten when it is inserted
    sets_.clear();
    if (tables_.groups.size() > (1u << 16)) tables_.groups.clear();  // bounded: the lists' groups are mapped again each frame
    vis_source_.clear();
    vis_group_.clear();
    order_.clear();
    loose_used_ = 0;
    frame_.order.clear();
    frame_.one_group = true;
    frame_.single_group = no_group;
    frame_.sorted_by_group = false;
    frame_.keys = nullptr;
    precompiled_used_ = 0;
    translucent_.clear();
    translucent_jobs_.clear();
    batching_.batches.clear();
    batching_.arena.clear();
    batching_.arena_slots.clear();
    batching_.instances = 0;
    stats_ = {};
}

std::uint32_t render_queue::prepare(frame_context& ctx, const camera& cam, std::uint8_t contexts, float viewport_height) {
    begin(ctx.pass_index, cam, contexts, viewport_height);
    for (std::uint32_t i = 0; i < ctx.lists.size(); ++i) {
        if (ctx.gpu && ctx.lists[i]->transform_count() > 0 && gpu_culling::refusal(ctx.lists[i], contexts).empty()) {
            gpu_sources_.push_back({ctx.lists[i], i});
            continue;
        }
        insert_visible(*ctx.lists[i], i, ctx.prof);
    }
    for (std::uint32_t i = 0; i < ctx.sets.size(); ++i) {
        if (ctx.gpu && gpu_culling::refusal(ctx.sets[i], contexts).empty()) {
            gpu_sources_.push_back({ctx.sets[i], i});
            continue;
        }
        insert_visible(*ctx.sets[i], i, ctx.prof);
    }
    sort(ctx.prof, ctx.sort);
    return instance_count();
}

void render_queue::map_groups(const job_groups& from, std::vector<std::uint32_t>& map) {
    map.resize(from.size());
    for (std::uint32_t g = 0; g < from.size(); ++g) {
        std::uint32_t q = job_groups::empty;
        for (const group_job& j : from.jobs(g)) q = tables_.groups.with(q, j);
        map[g] = q;
    }
    tables_.use.resize(tables_.groups.size());
    for (std::uint32_t q : map) {
        group_use u;
        for (const group_job& j : tables_.groups.jobs(q)) {
            if (!(j.contexts & view_.contexts)) continue;
            (j.translucent ? u.translucent : u.opaque) = true;
        }
        tables_.use[q] = u;
    }
}

void render_queue::insert_visible(const submission_list& list, std::uint32_t list_index, profiler& prof) {
    if (lists_.size() <= list_index) lists_.resize(list_index + 1, nullptr);
    if (tables_.of_list.size() <= list_index) tables_.of_list.resize(list_index + 1);
    lists_[list_index] = &list;
    const std::size_t n = list.transform_count();
    if (n == 0) return;
    const sphere_soa spheres{list.sphere_x().data(), list.sphere_y().data(), list.sphere_z().data(),
                             list.sphere_r().data(), n};
    const std::size_t chunks = (n + cull_chunk - 1) / cull_chunk;
    scratch_.mask.resize(n);
    {
        auto zone = prof.scoped(stage::cull);
        const frustum_planes planes = view_.frustum.planes;
        if (tables_.seen.size() <= list_index) tables_.seen.resize(list_index + 1);
        const bool stayed = tables_.seen[list_index].list == &list && tables_.seen[list_index].version == list.version();
        tables_.seen[list_index] = {&list, list.version()};
        if (const cull_grid* grid = stayed ? list.grid() : nullptr) {
            const cull_grid::counts c = grid->cull(planes, spheres, scratch_.mask.data());
            stats_.cells_outside += c.outside;
            stats_.cells_inside += c.inside;
            stats_.cells_straddling += c.straddling;
            stats_.spheres_tested += c.tested;
        } else {
            parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
                cull_spheres(planes, spheres, c * cull_chunk, std::min(n, (c + 1) * cull_chunk), scratch_.mask.data());
            });
            stats_.spheres_tested += static_cast<std::uint32_t>(n);
        }
    }

    auto zone = prof.scoped(stage::key);
    map_groups(list.groups(), tables_.of_list[list_index]);
    // A precompiled list's transforms keep their order (its stored jobs' order within a key);
    // the others get an order word each, for the depth sort.
    sequence* pre = nullptr;
    if (list.precompiled()) {
        if (precompiled_used_ == precompiled_.size()) precompiled_.emplace_back();
        pre = &precompiled_[precompiled_used_++];
    }
    const instance_record* records = list.records().data();
    const std::uint32_t* list_group = list.transform_groups().data();
    const std::uint32_t* to_queue = tables_.of_list[list_index].data();
    const std::uint32_t visible = key_visible(
        n, pre, [&](std::size_t t, std::size_t) { return std::uint64_t(reinterpret_cast<std::uintptr_t>(records + t)); },
        [&](std::size_t t) { return to_queue[list_group[t]]; },
        [&](std::size_t t) { return glm::vec3{spheres.x[t], spheres.y[t], spheres.z[t]}; });
    stats_.lod_instances[0] += visible;
}

void render_queue::insert_visible(const instance_set& set, std::uint32_t set_index, profiler& prof) {
    if (sets_.size() <= set_index) sets_.resize(set_index + 1, nullptr);
    if (tables_.of_set.size() <= set_index) tables_.of_set.resize(set_index + 1);
    if (set_views_.size() <= set_index) set_views_.resize(set_index + 1);
    sets_[set_index] = &set;
    const std::size_t n = set.size();
    if (n == 0) return;
    const std::size_t chunks = (n + cull_chunk - 1) / cull_chunk;
    scratch_.mask.resize(n);
    scratch_.depth.resize(n);
    scratch_.combination.resize(n);
    const std::span<std::uint8_t> levels = set.levels_of_pass(view_.pass);
    // The arrays the copy builds each visible instance's record from (encode_instances): they
    // do not change between the frame's preparation and its encoding.
    set_views_[set_index] = {.arrays = {.positions = set.positions().data(), .rotations = set.rotations().data(),
                                        .scales = set.scales().data(), .tints = set.tints().data(),
                                        .animations = set.animations().data()},
                             .show_levels = set.show_levels};
    map_groups(set.groups(), tables_.of_set[set_index]);
    const std::uint32_t* to_queue = tables_.of_set[set_index].data();
    // Which levels are sorted by depth: those the model asks to, and any drawing translucent jobs
    // (they interleave by depth with the frame's others). The others' instances go into a
    // sequence of their own in the set's order, grouped: `local` numbers the queue groups they
    // fall in (in queue group order), by the set's (level, variant).
    const std::uint32_t variants = set.variant_count();
    std::uint32_t sorted_levels = 0;
    for (std::uint32_t l = 0; l < set.level_count(); ++l) {
        bool sorted = set.depth_sorted(l);
        for (std::uint32_t v = 0; v < variants; ++v) sorted |= tables_.use[to_queue[set.group_of(l, v)]].translucent;
        if (sorted) sorted_levels |= 1u << l;
    }
    std::vector<std::uint32_t> local_group;
    for (std::uint32_t l = 0; l < set.level_count(); ++l)
        if (!(sorted_levels >> l & 1u))
            for (std::uint32_t v = 0; v < variants; ++v) local_group.push_back(to_queue[set.group_of(l, v)]);
    std::ranges::sort(local_group);
    local_group.erase(std::unique(local_group.begin(), local_group.end()), local_group.end());
    const std::size_t groups = local_group.size();
    // Per (level, variant): its queue group, and for an in-order level the index of that group
    // in local_group (no_group for a sorted level).
    struct combo {
        std::uint32_t group, loose;
        std::uint64_t source;  ///< an entry's source but for its instance index: set index, level, tag
    };
    std::vector<combo> combos(std::size_t(set.level_count()) * variants);
    for (std::uint32_t l = 0; l < set.level_count(); ++l)
        for (std::uint32_t v = 0; v < variants; ++v) {
            const std::uint32_t g = to_queue[set.group_of(l, v)];
            const auto in_order = std::uint32_t(std::ranges::lower_bound(local_group, g) - local_group.begin());
            combos[l * variants + v] = {g, sorted_levels >> l & 1u ? no_group : in_order,
                                        std::uint64_t(set_index) << 42 | std::uint64_t(l) << 34 | 1u};
        }
    // Visible instances per chunk, all and depth-sorted, and of each in-order group, counted
    // while the levels are picked: where each chunk's entries go.
    scratch_.chunk_visible.assign(chunks + 1, 0);
    scratch_.chunk_sorted.assign(chunks + 1, 0);
    scratch_.chunk_groups.assign(chunks * groups, 0);
    const std::uint8_t* variant = set.variants().data();
    {
        // Each instance's sphere is the model's, scaled, rotated and moved with it; its level
        // follows from the sphere's projected size, and its depth from the sphere's centre.
        auto zone = prof.scoped(stage::cull);
        const instance_cull_view cull{.planes = view_.frustum.planes, .eye = view_.camera.position(),
                                      .inv_far = 1.0f / view_.camera.far_plane(), .centre = set.bounds().center,
                                      .radius = set.bounds().radius, .lod_scale = view_.lod_scale, .perspective = view_.perspective};
        const glm::vec3* p = set.positions().data();
        const glm::quat* q = set.rotations().data();
        const float* s = set.scales().data();
        const lod_thresholds& th = set.thresholds();
        const bool lod = set.lod && view_.lod_scale > 0.0f;
        std::vector<std::array<std::uint32_t, max_lod_levels>> chunk_levels(chunks);
        std::uint16_t* const combination = scratch_.combination.data();
        const auto combination_count = std::uint32_t(combos.size());
        parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
            constexpr std::size_t block = 512;  // projected sizes on the stack, a block at a time
            float pixels[block];
            for (std::size_t b = c * cull_chunk, e = std::min(n, (c + 1) * cull_chunk); b < e; b += block) {
                const std::size_t m = std::min(block, e - b);
                cull_instances(cull, p + b, q + b, s + b, m, scratch_.mask.data() + b, scratch_.depth.data() + b, pixels);
                pick_levels(th, lod, variants, pixels, scratch_.mask.data() + b, variant + b, m, levels.data() + b, combination + b);
            }
            // The chunk's visible instances by (level, variant): per level, and per in-order group.
            std::uint32_t per_combination[max_lod_levels * 256];  // levels times variants (instance_set: at most 256)
            std::fill_n(per_combination, combination_count, 0u);
            const std::size_t first = c * cull_chunk;
            count_combinations(combination + first, std::min(n, first + cull_chunk) - first, combination_count, per_combination);
            std::array<std::uint32_t, max_lod_levels> counts{};
            std::uint32_t* in_group = scratch_.chunk_groups.data() + c * groups;
            for (std::uint32_t k = 0; k < combination_count; ++k) {
                counts[k / variants] += per_combination[k];
                if (combos[k].loose != no_group) in_group[combos[k].loose] += per_combination[k];
            }
            chunk_levels[c] = counts;
            for (std::uint32_t l = 0; l < max_lod_levels; ++l) {
                scratch_.chunk_visible[c + 1] += counts[l];
                if (sorted_levels >> l & 1u) scratch_.chunk_sorted[c + 1] += counts[l];
            }
        });
        stats_.spheres_tested += static_cast<std::uint32_t>(n);
        for (const auto& counts : chunk_levels)
            for (std::uint32_t l = 0; l < max_lod_levels; ++l) stats_.lod_instances[l] += counts[l];
    }
    auto zone = prof.scoped(stage::key);
    for (std::size_t c = 0; c < chunks; ++c) {
        scratch_.chunk_visible[c + 1] += scratch_.chunk_visible[c];
        scratch_.chunk_sorted[c + 1] += scratch_.chunk_sorted[c];
    }
    const std::uint32_t visible = scratch_.chunk_visible[chunks], sorted = scratch_.chunk_sorted[chunks];
    stats_.visible_transforms += visible;
    stats_.culled_instances += static_cast<std::uint32_t>(n) - visible;
    if (visible == 0) return;
    // The in-order sequence: each group's instances after the groups before it, each chunk's
    // after the chunks before it (chunk_groups becomes where each chunk's go).
    sequence* loose = nullptr;
    if (visible > sorted) {
        if (loose_used_ == loose_.size()) loose_.emplace_back();
        loose = &loose_[loose_used_++];
        loose->order.resize(visible - sorted);
        loose->group_first.assign(tables_.groups.size() + 1, 0);
        loose->keys = nullptr;
        loose->sorted_by_group = true;  // grouped as written
        loose->single_group = no_group;
        std::uint32_t at = 0, nonempty = 0;
        for (std::size_t g = 0; g < groups; ++g) {
            const std::uint32_t first = at;
            for (std::size_t c = 0; c < chunks; ++c) at += std::exchange(scratch_.chunk_groups[c * groups + g], at);
            loose->group_first[local_group[g] + 1] = at - first;
            if (at > first) ++nonempty, loose->single_group = local_group[g];
        }
        for (std::size_t g = 0; g < tables_.groups.size(); ++g) loose->group_first[g + 1] += loose->group_first[g];
        loose->one_group = nonempty == 1;
    }
    // Each visible instance's entry: its source, and where its level is sorted, its queue group
    // and a sort word (group, depth, visible index), else its place in the set's sequence (whose
    // group is where it stands: the queue group is not read for it). Its record is built from
    // the set's arrays as it is copied.
    const std::size_t base = vis_source_.size(), order_base = order_.size();
    vis_source_.resize(base + visible);
    vis_group_.resize(base + visible);
    order_.resize(order_base + sorted);
    const std::uint8_t* mask = scratch_.mask.data();
    std::vector<std::uint32_t> chunk_group(chunks, no_group);
    std::vector<std::uint8_t> chunk_mixed(chunks, 0);
    std::uint64_t* const sources = vis_source_.data();
    std::uint32_t* const queue_groups = vis_group_.data();
    std::uint32_t* const loose_order = loose ? loose->order.data() : nullptr;
    const float* const depths = scratch_.depth.data();  // over the far plane
    const std::uint16_t* const combination = scratch_.combination.data();
    // The vector path's table: with one or two in-order groups and at most sixteen (level,
    // variant) numbers.
    in_order_table table;
    const bool sixteen = groups <= 2 && combos.size() <= 16 && has_key_sixteen();
    if (sixteen)
        for (std::size_t k = 0; k < 16; ++k) {
            table.source[k] = k < combos.size() ? combos[k].source : 0;
            table.group[k] = k < combos.size() && combos[k].loose != no_group ? combos[k].loose : 2u;
        }
    parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
        std::size_t v = base + scratch_.chunk_visible[c];
        std::uint64_t* order = order_.data() + order_base + scratch_.chunk_sorted[c];
        std::uint32_t* at = scratch_.chunk_groups.data() + c * groups;  // this chunk's place in each group
        std::uint32_t first_group = no_group;
        bool mixed = false;
        // Instance i's entry: its source, and its sort word, or its place in its in-order
        // group (put(group) writes v there).
        auto entry = [&](std::size_t i, auto&& put) {
            const combo& k = combos[combination[i]];
            sources[v] = k.source | std::uint64_t(i) << 2;
            if (k.loose != no_group) {
                put(k.loose);
            } else {
                queue_groups[v] = k.group;
                *order++ = std::uint64_t(k.group & 0xff) << 56 | std::uint64_t(sort_key::quantize_depth(depths[i])) << 32 | std::uint64_t(v);
                mixed |= first_group != no_group && k.group != first_group;
                if (first_group == no_group) first_group = k.group;
            }
            ++v;
        };
        const std::size_t first = c * cull_chunk, last = std::min(n, (c + 1) * cull_chunk);
        if (groups <= 2) {
            // One or two in-order groups (the usual: a level's variants): where the next of each
            // goes is held in a register and picked without a branch, where an increment in
            // memory would wait on the last one to the same group.
            std::uint32_t* next0 = groups > 0 ? loose_order + at[0] : nullptr;
            std::uint32_t* next1 = groups > 1 ? loose_order + at[1] : nullptr;
            auto one = [&](std::size_t i) {
                entry(i, [&](std::uint32_t group) {
                    const bool second = group == 1;
                    *(second ? next1 : next0) = static_cast<std::uint32_t>(v);
                    next0 += !second;
                    next1 += second;
                });
            };
            // Sixteen at a time where the processor can (a block with a depth-sorted instance
            // one at a time), then the rest.
            std::size_t i = first;
            if (sixteen)
                for (; i + 16 <= last; i += 16)
                    if (!key_sixteen(table, mask, combination, i, sources, v, next0, next1)) for_each_nonzero(mask, i, i + 16, one);
            for_each_nonzero(mask, i, last, one);
        } else {
            for_each_nonzero(mask, first, last, [&](std::size_t i) {
                entry(i, [&](std::uint32_t group) { loose_order[at[group]++] = static_cast<std::uint32_t>(v); });
            });
        }
        chunk_group[c] = first_group;
        chunk_mixed[c] = mixed;
    });
    for (std::size_t c = 0; c < chunks; ++c)
        if (chunk_group[c] != no_group) frame_.note_group(chunk_group[c], chunk_mixed[c]);
}

// The mask's visible transforms (of n), appended to the frame's in order, in parallel chunks:
// each gets its source and queue group, and an order word from the depth of centre(t), unless
// `kept` is a precompiled list's sequence, which keeps them in order instead. Returns how many
// were visible.
template <class Source, class Group, class Centre>
std::uint32_t render_queue::key_visible(std::size_t n, sequence* kept, Source source, Group group, Centre centre) {
    const std::size_t chunks = (n + cull_chunk - 1) / cull_chunk;
    // Compaction: count each chunk's visible transforms, then each chunk writes its own range.
    scratch_.chunk_visible.assign(chunks + 1, 0);
    const std::uint8_t* mask = scratch_.mask.data();
    parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
        std::uint32_t count = 0;
        for (std::size_t i = c * cull_chunk, e = std::min(n, (c + 1) * cull_chunk); i < e; ++i) count += mask[i];
        scratch_.chunk_visible[c + 1] = count;
    });
    for (std::size_t c = 0; c < chunks; ++c) scratch_.chunk_visible[c + 1] += scratch_.chunk_visible[c];
    const std::uint32_t visible = scratch_.chunk_visible[chunks];
    stats_.visible_transforms += visible;
    stats_.culled_instances += static_cast<std::uint32_t>(n) - visible;
    if (visible == 0) return 0;

    const std::size_t base = vis_source_.size();
    vis_source_.resize(base + visible);
    vis_group_.resize(base + visible);
    if (kept) {
        kept->order.resize(visible);
        kept->one_group = true;
        kept->single_group = no_group;
    }
    const std::size_t order_base = order_.size();
    if (!kept) order_.resize(order_base + visible);
    const glm::vec3 eye = view_.camera.position();
    const float inv_far = 1.0f / view_.camera.far_plane();
    std::vector<std::uint32_t> chunk_group(chunks, 0);
    std::vector<std::uint8_t> chunk_mixed(chunks, 0);
    parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
        std::size_t v = base + scratch_.chunk_visible[c];
        std::uint64_t* order = kept ? nullptr : order_.data() + order_base + scratch_.chunk_visible[c];
        std::uint32_t* keep = kept ? kept->order.data() + scratch_.chunk_visible[c] : nullptr;
        std::uint32_t first_group = no_group;
        bool mixed = false;
        for_each_nonzero(mask, c * cull_chunk, std::min(n, (c + 1) * cull_chunk), [&](std::size_t t) {
            const std::uint32_t g = group(t);
            vis_source_[v] = source(t, v);
            vis_group_[v] = g;
            if (kept) {
                *keep++ = static_cast<std::uint32_t>(v);
            } else {
                const std::uint32_t depth = sort_key::quantize_depth(glm::length(centre(t) - eye) * inv_far);
                *order++ = std::uint64_t(g & 0xff) << 56 | std::uint64_t(depth) << 32 | std::uint64_t(v);
            }
            mixed |= first_group != no_group && g != first_group;
            if (first_group == no_group) first_group = g;
            ++v;
        });
        chunk_group[c] = first_group;
        chunk_mixed[c] = mixed;
    });
    sequence& into = kept ? *kept : frame_;
    for (std::size_t c = 0; c < chunks; ++c)
        if (chunk_group[c] != no_group) into.note_group(chunk_group[c], chunk_mixed[c]);
    if (kept) kept->partition(vis_group_, tables_.groups.size());
    return visible;
}

void render_queue::sequence::note_group(std::uint32_t g, bool mixed) {
    if (mixed || (single_group != no_group && single_group != g)) one_group = false;
    if (single_group == no_group) single_group = g;
}

void render_queue::sequence::partition(std::span<const std::uint32_t> vis_group, std::size_t groups) {
    // Each group's transforms in order: a stable counting partition by group (or, sorted by
    // group already, only the counts).
    const auto m = static_cast<std::uint32_t>(order.size());
    group_first.assign(groups + 1, 0);
    if (one_group) {
        if (single_group != no_group)
            for (std::size_t g = single_group; g < groups; ++g) group_first[g + 1] = m;
        return;
    }
    if (sorted_by_group) {
        for (std::uint32_t k = 0; k < m; ++k) ++group_first[(keys[k] >> 56) + 1];  // the group byte: no gather
    } else {
        for (std::uint32_t v : order) ++group_first[vis_group[v] + 1];
    }
    for (std::size_t g = 0; g < groups; ++g) group_first[g + 1] += group_first[g];
    if (sorted_by_group) return;
    by_group.resize(m);
    std::vector<std::uint32_t> at(group_first.begin(), group_first.end() - 1);
    for (std::uint32_t v : order) by_group[at[vis_group[v]]++] = v;
}

void render_queue::sort(profiler& prof, sort_algorithm algorithm) {
    {
        auto zone = prof.scoped(stage::sort);
        sort_translucent(algorithm);  // from order_ in submission order, before it is sorted
        // Up to 256 queue groups, the group byte sorts too; past that it is left out (the
        // transforms are partitioned by group after).
        const bool by_group = tables_.groups.size() <= 256 && !frame_.one_group;
        const std::uint64_t sorted_bits = depth_bits | (by_group ? group_bits : 0);
        // Order words are unique (the visible index), so every sort gives the same order.
        const std::uint64_t compared = sorted_bits | index_bits;
        stats_.sort_entries = static_cast<std::uint32_t>(order_.size() + translucent_.size());
        sort_with(
            algorithm, order_, order_scratch_,
            [&](std::uint64_t a, std::uint64_t b) { return (a & compared) < (b & compared); },
            [&](auto& v, auto& scratch) { radix_sort(v, scratch, sorted_bits); });
        frame_.sorted_by_group = by_group;
        frame_.keys = by_group ? order_.data() : nullptr;
        const std::size_t m = order_.size();
        frame_.order.resize(m);
        const std::size_t chunks = (m + copy_chunk - 1) / copy_chunk;
        parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
            for (std::size_t i = c * copy_chunk, e = std::min(m, (c + 1) * copy_chunk); i < e; ++i)
                frame_.order[i] = static_cast<std::uint32_t>(order_[i]);
        });
        frame_.partition(vis_group_, tables_.groups.size());
    }
    auto zone = prof.scoped(stage::encode);
    build_batches();
}

void render_queue::sort_translucent(sort_algorithm algorithm) {
    bool any = false;
    for (std::uint32_t q = 0; q < tables_.use.size() && !any; ++q) any = tables_.use[q].translucent;
    if (!any) return;
    for (std::uint64_t word : order_) {
        const auto v = static_cast<std::uint32_t>(word);
        const std::uint32_t g = vis_group_[v];
        if (!tables_.use[g].translucent) continue;
        const auto depth = static_cast<std::uint32_t>((word >> 32) & sort_key::depth_mask);
        const std::span<const group_job> jobs = tables_.groups.jobs(g);
        for (std::uint32_t j = 0; j < jobs.size(); ++j) {
            if (!jobs[j].translucent || !(jobs[j].contexts & view_.contexts)) continue;
            translucent_.push_back({sort_key::encode(view_.pass, true, jobs[j].material_key, depth),
                                    static_cast<std::uint32_t>(translucent_jobs_.size())});
            translucent_jobs_.push_back({v, j});
        }
    }
    sort_with(
        algorithm, translucent_, translucent_scratch_,
        [](const sort_entry& a, const sort_entry& b) { return a.key != b.key ? a.key < b.key : a.seq < b.seq; },
        [](std::vector<sort_entry>& v, std::vector<sort_entry>& scratch) { radix_sort(v, scratch); });
}

render_queue::identity render_queue::identity_of(std::uint32_t group, std::uint32_t slot) const {
    const group_job& j = tables_.groups.jobs(group)[slot];
    return {j.material, j.mesh, j.submesh};
}

void render_queue::add_elements(const identity& what, const std::uint32_t* visible, const std::uint32_t* slots,
                                std::uint32_t slot, std::uint32_t count) {
    if (count == 0) return;
    if (batching_.batches.empty() || !(batching_.batches.back().what == what)) {
        batching_.batches.push_back({.what = what, .visible = visible, .slots = slots, .slot = slot, .count = count});
        return;
    }
    for (std::uint32_t k = 0; k < count; ++k) add_element(what, visible[k], slots ? slots[k] : slot);
}

void render_queue::add_element(const identity& what, std::uint32_t visible, std::uint32_t slot) {
    if (!batching_.batches.empty() && batching_.batches.back().what == what) {
        batch& b = batching_.batches.back();
        if (!b.in_arena) {  // a span so far: its instances move to the arena, where the run goes on
            b.arena = batching_.arena.size();
            for (std::uint32_t k = 0; k < b.count; ++k) {
                batching_.arena.push_back(b.visible[k]);
                batching_.arena_slots.push_back(b.slots ? b.slots[k] : b.slot);
            }
            b.in_arena = true;
        }
        batching_.arena.push_back(visible);
        batching_.arena_slots.push_back(slot);
        ++b.count;
        return;
    }
    batching_.batches.push_back({.what = what, .arena = batching_.arena.size(), .count = 1, .in_arena = true});
    batching_.arena.push_back(visible);
    batching_.arena_slots.push_back(slot);
}

std::vector<render_queue::use> render_queue::uses_of(const sequence& s, bool translucent) const {
    std::vector<use> uses;
    // A sequence partitioned while the frame's sources were still being inserted (a precompiled
    // list's, a set's in-order levels) knows the groups there were then: the later are not in it.
    const std::size_t groups = std::min<std::size_t>(tables_.groups.size(), s.group_first.empty() ? 0 : s.group_first.size() - 1);
    for (std::uint32_t g = 0; g < groups; ++g) {
        if (s.group_first[g + 1] == s.group_first[g] || !(translucent ? tables_.use[g].translucent : tables_.use[g].opaque)) continue;
        const std::span<const group_job> jobs = tables_.groups.jobs(g);
        for (std::uint32_t j = 0; j < jobs.size(); ++j)
            if (jobs[j].translucent == translucent && (jobs[j].contexts & view_.contexts)) {
                const std::uint32_t geometry = translucent ? 0 : sort_key::geometry_of(jobs[j].mesh.index, jobs[j].submesh);
                uses.push_back({std::uint32_t(jobs[j].material_key) << 15 | geometry, g, j});
            }
    }
    std::sort(uses.begin(), uses.end());
    return uses;
}

// The jobs of one bucket (material and geometry) in sequence `s`: [first, last) of its uses.
void render_queue::add_bucket(const sequence& s, const use* first, const use* last) {
    const std::uint32_t* grouped = s.grouped();
    const std::uint32_t g = first->group;
    if (last - first == 1) {
        // The common case: one job of one group draws with this material, so its batch is the
        // group's transforms as they stand in the sequence.
        add_elements(identity_of(g, first->slot), grouped + s.group_first[g], nullptr, first->slot,
                     s.group_first[g + 1] - s.group_first[g]);
        return;
    }
    if (std::all_of(first, last, [&](const use& x) { return x.group == g; })) {
        for (std::uint32_t k = s.group_first[g]; k < s.group_first[g + 1]; ++k)
            for (const use* x = first; x < last; ++x) add_element(identity_of(g, x->slot), grouped[k], x->slot);
        return;
    }
    // Several groups share the material: their transforms interleave in the sequence's order,
    // which the frame's order words give (depth, then index) and otherwise the order itself.
    const bool keyed = s.keys != nullptr;
    if (!keyed) {
        if (rank_.size() < vis_source_.size()) rank_.resize(vis_source_.size());
        for (std::uint32_t k = 0; k < s.order.size(); ++k) rank_[s.order[k]] = k;
    }
    auto rank = [&](std::uint32_t at) -> std::uint64_t {
        return keyed ? s.keys[at] & (depth_bits | index_bits) : rank_[grouped[at]];
    };
    struct head {
        std::uint32_t at, end;
        const use *first, *last;
    };
    std::vector<head> heads;
    for (const use* x = first; x < last;) {
        const use* y = x;
        while (y < last && y->group == x->group) ++y;
        heads.push_back({s.group_first[x->group], s.group_first[x->group + 1], x, y});
        x = y;
    }
    for (;;) {
        head* best = nullptr;
        for (head& h : heads)
            if (h.at < h.end && (!best || rank(h.at) < rank(best->at))) best = &h;
        if (!best) break;
        const std::uint32_t v = grouped[best->at++];
        for (const use* x = best->first; x < best->last; ++x) add_element(identity_of(x->group, x->slot), v, x->slot);
    }
}

// The jobs of `from`'s sequences, opaque or translucent, by bucket (material, then geometry);
// within one,
// sequence by sequence in the order given.
void render_queue::add_by_key(std::span<const sequence* const> from, bool translucent) {
    std::vector<std::vector<use>> uses;
    for (const sequence* s : from) uses.push_back(uses_of(*s, translucent));
    std::vector<std::size_t> at(from.size(), 0);
    for (;;) {
        constexpr std::uint32_t none = std::uint32_t(1) << 31;  // past every 31-bit bucket: none left
        std::uint32_t key = none;
        for (std::size_t s = 0; s < from.size(); ++s)
            if (at[s] < uses[s].size()) key = std::min<std::uint32_t>(key, uses[s][at[s]].key);
        if (key == none) return;
        for (std::size_t s = 0; s < from.size(); ++s) {
            std::size_t end = at[s];
            while (end < uses[s].size() && uses[s][end].key == key) ++end;
            if (end > at[s]) add_bucket(*from[s], uses[s].data() + at[s], uses[s].data() + end);
            at[s] = end;
        }
    }
}

void render_queue::build_batches() {
    batching_.batches.clear();
    batching_.arena.clear();
    batching_.arena_slots.clear();
    batching_.instances = 0;
    const std::span<const sequence> pre(precompiled_.data(), precompiled_used_);

    // Opaque jobs by material key. A precompiled list's stored keys have depth 0, so its jobs
    // come first among those of their key, list by list; the frame's follow, front to back.
    std::vector<const sequence*> from;
    for (const sequence& p : pre) from.push_back(&p);
    from.push_back(&frame_);
    for (std::size_t k = 0; k < loose_used_; ++k) from.push_back(&loose_[k]);  // the sets' in-order levels, after
    add_by_key(from, false);
    // Translucent jobs: the frame's, back to front; then the precompiled lists' by stored key
    // (depth 0, nearest: drawn last), list by list within a key.
    for (const sort_entry& e : translucent_) {
        const stored_job& j = translucent_jobs_[e.seq];
        add_element(identity_of(vis_group_[j.visible], j.slot), j.visible, j.slot);
    }
    from.resize(pre.size());  // only the precompiled lists keep stored translucent jobs
    add_by_key(from, true);

    // The arena is complete: batches formed element by element point into it now.
    for (batch& b : batching_.batches)
        if (b.in_arena) {
            b.visible = batching_.arena.data() + b.arena;
            b.slots = batching_.arena_slots.data() + b.arena;
        }

    const batch* written = nullptr;  // the last batch that wrote its own range
    batching_.written.clear();
    std::uint32_t jobs = 0;
    for (std::size_t k = 0; k < batching_.batches.size(); ++k) {
        batch& b = batching_.batches[k];
        jobs += b.count;
        const bool same = written && written->count == b.count &&
                          (written->visible == b.visible ||
                           std::memcmp(written->visible, b.visible, b.count * sizeof(std::uint32_t)) == 0);
        if (same) {
            b.instance = written->instance;  // shares the range of the batch that wrote it
        } else {
            b.instance = batching_.instances;
            batching_.instances += b.count;
            written = &b;
            batching_.written.push_back(static_cast<std::uint32_t>(k));
        }
    }
    stats_.jobs = jobs;
    stats_.instances_written = batching_.instances;
}

std::vector<render_queue::job_ref> render_queue::sorted_jobs() const {
    std::vector<job_ref> out;
    for (const batch& b : batching_.batches)
        for (std::uint32_t k = 0; k < b.count; ++k) {
            const std::uint64_t source = vis_source_[b.visible[k]];
            if (source & 1) {  // an instance set's
                out.push_back({set_bit | std::uint32_t(source >> 42), std::uint32_t(source >> 2)});
                continue;
            }
            // A list's visible transform is known by where it is: the list whose records hold it.
            const auto* t = reinterpret_cast<const instance_record*>(source);
            for (std::uint32_t l = 0; l < lists_.size(); ++l) {
                const std::span<const instance_record> all = lists_[l] ? lists_[l]->records() : std::span<const instance_record>{};
                if (t < all.data() || t >= all.data() + all.size()) continue;
                out.push_back({l, lists_[l]->job_index(std::uint32_t(t - all.data()), b.slots ? b.slots[k] : b.slot)});
                break;
            }
        }
    return out;
}

void render_queue::write_record(std::uint64_t source, std::byte* to) const {
    if (!(source & 1)) {  // a list's record, where the list holds it
        std::memcpy(to, reinterpret_cast<const void*>(source), instance_stride);
        return;
    }
    // An instance set's, from its arrays.
    const set_view& s = set_views_[source >> 42];
    const auto i = std::uint32_t(source >> 2 & 0xffffffffu);
    const std::uint32_t tint = s.show_levels ? instance_set::level_color(std::uint32_t(source >> 34 & 0xff)) : s.arrays.tints[i];
    write_set_record(s.arrays, i, tint, to);
}

void render_queue::write_records_in_order(const std::uint32_t* v, const std::uint32_t* v_end, std::byte* to) const {
    // A set's instances in its order: their indices a run at a time, and the run's records
    // built four at a time (write_set_records). Others, and a set drawn in its levels' colours,
    // one by one.
    constexpr std::size_t run = 64;
    std::uint32_t index[run];
    while (v < v_end) {
        const std::uint64_t first = vis_source_[*v];
        const set_view* s = first & 1 ? &set_views_[first >> 42] : nullptr;
        if (!s || s->show_levels) {
            write_record(first, to);
            ++v, to += instance_stride;
            continue;
        }
        std::size_t m = 0;
        for (; m < run && v + m < v_end; ++m) {
            const std::uint64_t source = vis_source_[v[m]];
            if ((source & 1) == 0 || (source >> 42) != (first >> 42)) break;
            index[m] = std::uint32_t(source >> 2 & 0xffffffffu);
        }
        write_set_records(s->arrays, index, m, to);
        v += m, to += m * instance_stride;
    }
}

void render_queue::prefetch_record(std::uint64_t source) const {
    if (!(source & 1)) {
        __builtin_prefetch(reinterpret_cast<const void*>(source));
        return;
    }
    const set_view& s = set_views_[source >> 42];
    const auto i = std::size_t(source >> 2 & 0xffffffffu);
    __builtin_prefetch(s.arrays.positions + i);
    __builtin_prefetch(s.arrays.rotations + i);
    __builtin_prefetch(s.arrays.scales + i);
    __builtin_prefetch(s.arrays.tints + i);
    __builtin_prefetch(s.arrays.animations + i);
}

void render_queue::encode_instances(frame_context& ctx, const occlusion_pass* occlusion) {
    auto zone = ctx.prof.scoped(stage::encode);
    occlusion_ = occlusion ? std::optional<occlusion_pass>(*occlusion) : std::nullopt;
    cull_on_gpu(ctx);
    if (batching_.instances == 0) return;
    // In place into the frame's mapped instance memory (the one copy of each transform), or into
    // the stream's data for an update_buffer where there is none.
    const std::size_t bytes = std::size_t(batching_.instances) * instance_stride;
    const std::size_t at = std::size_t(ctx.first_instance) * instance_stride;
    const bool in_place = !ctx.instance_memory.empty();
    if (in_place && (at > ctx.instance_memory.size() || bytes > ctx.instance_memory.size() - at)) {
        log(log_level::error, log_code::out_of_range, "render_queue: the frame's instance memory is too small; instances not written");
        return;
    }
    blob data;
    std::byte* out = nullptr;
    if (in_place) {
        out = ctx.instance_memory.data() + at;
    } else {
        const auto allocation = ctx.stream.allocate_data(bytes);
        data = allocation.first;
        out = allocation.second;
    }
    // The copy's pieces, each part of one written batch. A batch of a set's instances in the
    // set's order (a loose sequence's) is cut where the set's copy blocks are, and the pieces of
    // one culling chunk go together, block by block: split evenly over the threads, each thread
    // copies the agents it culled and keyed, whose lines its cache holds (and which the
    // application's next update, split the same way, writes on the same thread). Other batches
    // are cut into fixed pieces, so that one large batch copies on every thread.
    struct piece {
        std::uint32_t batch, first, last;  ///< written batch; instances [first, last) of it
        bool streams;                      ///< read in the set's order: no prefetch
    };
    std::vector<piece> pieces;
    std::vector<std::uint32_t> loose_block;  // of pieces: the set's copy block, for the loose ones
    auto is_loose = [&](const batch& b) {
        for (std::size_t k = 0; k < loose_used_; ++k) {
            const std::uint32_t* o = loose_[k].order.data();
            if (!std::less<>{}(b.visible, o) && std::less<>{}(b.visible, o + loose_[k].order.size())) return true;
        }
        return false;
    };
    auto instance_of = [&](std::uint32_t v) { return std::uint32_t(vis_source_[v] >> 2 & 0xffffffffu); };
    for (std::uint32_t w = 0; w < batching_.written.size(); ++w) {
        const batch& b = batching_.batches[batching_.written[w]];
        if (is_loose(b)) {
            for (std::uint32_t i = 0; i < b.count;) {
                const std::uint32_t block = instance_of(b.visible[i]) / std::uint32_t(copy_block);
                const std::uint32_t limit = (block + 1) * std::uint32_t(copy_block);
                const auto end = std::uint32_t(std::partition_point(b.visible + i, b.visible + b.count,
                                                                    [&](std::uint32_t v) { return instance_of(v) < limit; }) - b.visible);
                loose_block.push_back(block);
                pieces.push_back({w, i, end, true});
                i = end;
            }
            continue;
        }
        for (std::uint32_t i = 0; i < b.count; i += std::uint32_t(copy_chunk)) {
            loose_block.push_back(std::uint32_t(-1));
            pieces.push_back({w, i, std::min(b.count, i + std::uint32_t(copy_chunk)), false});
        }
    }
    // Tasks: the loose pieces by culling chunk (block by block), then the others one by one.
    std::vector<std::size_t> order(pieces.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::ranges::stable_sort(order, {}, [&](std::size_t k) { return loose_block[k]; });
    constexpr auto blocks_per_chunk = std::uint32_t(cull_chunk / copy_block);
    auto chunk_of = [&](std::size_t k) { return loose_block[order[k]] / blocks_per_chunk; };
    std::vector<std::size_t> task_first;
    for (std::size_t k = 0; k < order.size(); ++k)
        if (k == 0 || loose_block[order[k]] == std::uint32_t(-1) || chunk_of(k) != chunk_of(k - 1)) task_first.push_back(k);
    task_first.push_back(order.size());
    parallel_for(std::size_t(0), task_first.size() - 1, [&](std::size_t t) {
        for (std::size_t k = task_first[t]; k < task_first[t + 1]; ++k) {
            const piece& pc = pieces[order[k]];
            const batch& b = batching_.batches[batching_.written[pc.batch]];
            std::byte* dst = out + std::size_t(b.instance + pc.first) * instance_stride;
            const std::uint32_t* v = b.visible + pc.first;
            const std::uint32_t* v_end = b.visible + pc.last;
            if (pc.streams) {
                write_records_in_order(v, v_end, dst);
                continue;
            }
            // A gather in depth order: each source is a miss, so the ones a few ahead are fetched
            // early (their entries further ahead still).
            constexpr std::ptrdiff_t ahead = 8;
            for (; v < v_end; ++v, dst += instance_stride) {
                if (v_end - v > 2 * ahead) __builtin_prefetch(vis_source_.data() + v[2 * ahead]);
                if (v_end - v > ahead) prefetch_record(vis_source_[v[ahead]]);
                write_record(vis_source_[*v], dst);
            }
        }
    });
    if (!in_place)
        ctx.stream.update_buffer({.buffer = ctx.instance_buffer, .offset = ctx.instance_base + at, .data = data});
}

namespace {

std::string name_of(const gpu_source& g) {
    return (std::holds_alternative<const instance_set*>(g.source) ? "instance set " : "submission list ") + std::to_string(g.index);
}

// Triangles a GPU-culled source draws for `c`: per level for a set; for a list of one job group,
// its jobs' in the pass's contexts per transform (a list of several groups is left out: its
// counts are not per group).
std::uint64_t triangles_of(const gpu_source& g, const gpu_cull_counts& c, const scene_database& scene, std::uint8_t contexts) {
    if (const instance_set* const* set = std::get_if<const instance_set*>(&g.source)) {
        std::uint64_t t = 0;
        for (std::uint32_t l = 0; l < max_lod_levels; ++l) t += std::uint64_t(c.lod_instances[l]) * (*set)->triangles(l);
        return t;
    }
    const job_groups& groups = std::get<const submission_list*>(g.source)->groups();
    if (groups.size() != 1) return 0;
    std::uint64_t per = 0;
    for (const group_job& j : groups.jobs(0)) {
        const mesh* m = scene.get(j.mesh);
        if (m && (j.contexts & contexts) && j.submesh < m->submeshes.size()) per += m->submeshes[j.submesh].index_count / 3;
    }
    return per * c.visible();
}

}  // namespace

void render_queue::cull_on_gpu(frame_context& ctx) {
    if (gpu_sources_.empty() || !ctx.gpu) return;
    const gpu_cull_view view{.planes = view_.frustum.planes, .eye = view_.camera.position(), .lod_scale = view_.lod_scale,
                             .perspective = view_.perspective, .inv_far = 1.0f / view_.camera.far_plane(), .contexts = view_.contexts,
                             .occlusion = occlusion_.has_value(), .view_projection = view_.camera.view_projection(),
                             .extent = occlusion_ ? occlusion_->extent : glm::uvec2(0)};
    for (const gpu_source& g : gpu_sources_) {
        if (status s = ctx.gpu->cull(ctx, g.source, view); !s) {
            log(log_level::error, s.err().code, "render_queue: GPU culling of " + name_of(g) + " failed; not drawn: " +
                                                    s.err().message);
            continue;
        }
        const gpu_cull_counts c = ctx.gpu->counts(view_.pass, g.source);
        ++stats_.gpu_sets;
        if (!c.valid) continue;
        stats_.gpu_counts_frame = c.frame;
        stats_.visible_transforms += c.visible();
        stats_.gpu_visible += c.visible();
        stats_.culled_instances += c.culled;
        stats_.occluded_instances += c.occluded;
        for (std::uint32_t l = 0; l < max_lod_levels; ++l) stats_.lod_instances[l] += c.lod_instances[l];
        stats_.triangles += triangles_of(g, c, ctx.scene, view_.contexts);
    }
}

void render_queue::cull_late(frame_context& ctx) {
    if (!occlusion_ || !ctx.gpu) return;
    auto zone = ctx.prof.scoped(stage::encode);
    if (status s = ctx.gpu->build_pyramid(ctx, occlusion_->target, occlusion_->extent); !s) {
        log(log_level::error, s.err().code, "render_queue: the depth pyramid could not be built; late draws left out: " +
                                                s.err().message);
        return;
    }
    for (const gpu_source& g : gpu_sources_)
        if (status s = ctx.gpu->cull_late(ctx, g.source); !s)
            log(log_level::error, s.err().code, "render_queue: late culling of " + name_of(g) + " failed: " + s.err().message);
}

void render_queue::draw_on_gpu(frame_context& ctx) {
    std::vector<cull_source> sources;
    sources.reserve(gpu_sources_.size());
    for (const gpu_source& g : gpu_sources_) sources.push_back(g.source);
    ctx.gpu->draw(ctx, sources, stats_);
}

void render_queue::encode_late_draws(frame_context& ctx) {
    if (!occlusion_ || !ctx.gpu) return;
    draw_on_gpu(ctx);
}

void render_queue::encode_draws(frame_context& ctx) {
    if (ctx.gpu) draw_on_gpu(ctx);
    if (batching_.batches.empty()) return;
    const auto start = profiler::clock::now();
    double handing_over_ms = 0;  // in ctx.range_encoded: the renderer's, not the encoder's
    auto range_done = [&](std::size_t first, std::size_t last) {
        if (!ctx.range_encoded) return;
        std::uint32_t jobs = 0;
        for (std::size_t k = first; k < last; ++k) jobs += batching_.batches[k].count;
        handing_over_ms += ctx.range_encoded(jobs);
    };
    const std::size_t ranges = (batching_.batches.size() + batches_per_range - 1) / batches_per_range;
    if (ranges == 1) {
        encode_range(ctx, 0, batching_.batches.size(), ctx.stream, stats_);
        range_done(0, batching_.batches.size());
        ctx.prof.record(stage::encode, start, profiler::clock::now(), handing_over_ms);
        return;
    }
    // Ranges are fixed by batch count, not thread count, so the stream is the same for any
    // number of threads. Each is encoded into its own stream, then appended in order.
    if (batching_.range_streams.size() < ranges) batching_.range_streams.resize(ranges);
    std::vector<queue_stats> range_stats(ranges);
    parallel_for(std::size_t(0), ranges, [&](std::size_t r) {
        command_stream& rs = batching_.range_streams[r];
        rs.clear();
        const std::size_t first = r * batches_per_range, last = std::min(batching_.batches.size(), first + batches_per_range);
        rs.begin_range({.index = std::uint32_t(r)});
        encode_range(ctx, first, last, rs, range_stats[r]);
    });
    for (std::size_t r = 0; r < ranges; ++r) {
        ctx.stream.append(batching_.range_streams[r]);
        stats_.batches += range_stats[r].batches;
        stats_.binds_skipped += range_stats[r].binds_skipped;
        stats_.triangles += range_stats[r].triangles;
        range_done(r * batches_per_range, std::min(batching_.batches.size(), (r + 1) * batches_per_range));
    }
    ctx.prof.record(stage::encode, start, profiler::clock::now(), handing_over_ms);
}

void render_queue::encode_range(frame_context& ctx, std::size_t first, std::size_t last, command_stream& s,
                                queue_stats& st) const {
    bound_state bound;  // a range starts with nothing bound
    s.bind_instances({.buffer = ctx.instance_buffer, .offset = ctx.instance_base});

    for (std::size_t k = first; k < last; ++k) {
        const batch& b = batching_.batches[k];
        const mesh* m = ctx.scene.get(b.what.mesh);
        const material* mat = ctx.scene.get(b.what.material);
        if (!m || !mat || b.what.submesh >= m->submeshes.size()) {
            log(log_level::error, log_code::stale_handle, "render_queue: a job's mesh or material is gone; batch skipped");
            continue;
        }
        const submesh& sm = m->submeshes[b.what.submesh];
        for (const material_pass& mp : mat->passes) {
            if (!(material_context::bit(mp.context) & view_.contexts)) continue;
            st.binds_skipped += bound.bind(s, mp, *m);
            st.triangles += std::uint64_t(sm.index_count / 3) * b.count;
            s.draw_indexed({.index_count = sm.index_count,
                            .first_index = sm.first_index,
                            .base_vertex = sm.base_vertex,
                            .instance_count = b.count,
                            .first_instance = ctx.first_instance + b.instance});
            ++st.batches;
        }
    }
}

}  // namespace pace
