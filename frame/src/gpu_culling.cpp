#include "gpu_culling.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <numeric>

#include "pace/stream/barrier.hpp"
#include "bound_state.hpp"
#include "gpu_cull_blocks.hpp"
#include "pace/stream/indirect.hpp"
#include "pace/frame/scene_database.hpp"
#include "pace/frame/sort_key.hpp"

namespace pace {

namespace {

constexpr std::uint64_t counters_bytes = PACE_CULL_COUNTERS_BYTES;
constexpr std::uint64_t sort_at = PACE_CULL_SORT_AT;
constexpr std::uint64_t arguments_at = PACE_CULL_DRAWS_AT;
constexpr std::uint32_t stage_stride = 256;  // storage_offset_alignment
constexpr std::uint32_t no_class = 0xffffffffu;  // no group, no level drawn before
// The stage words, one every stage_stride bytes: gpu_cull.comp's stages, then gpu_sort.comp's
// (stage, shift) for its four stages of each of its four passes.
enum cull_stage : std::uint32_t {
    classify = PACE_CULL_CLASSIFY,
    scan = PACE_CULL_SCAN,
    compact = PACE_CULL_COMPACT,
    arguments = PACE_CULL_ARGUMENTS,
    gather = PACE_CULL_GATHER,
    occlusion_test = PACE_CULL_OCCLUSION_TEST,
    compact_late = PACE_CULL_COMPACT_LATE,
    cull_stages = PACE_CULL_STAGES
};
constexpr std::uint32_t sort_passes = 4, sort_stages = 4;
std::uint64_t sort_stage_at(std::uint32_t pass, std::uint32_t stage) {
    return std::uint64_t(cull_stages + pass * sort_stages + stage) * stage_stride;
}

std::uint32_t workgroups_of(std::uint32_t n) { return (n + gpu_culling::workgroup - 1) / gpu_culling::workgroup; }

// Room for n and a quarter more, so a crowd that grows a little does not remake its buffers.
std::uint32_t grown(std::uint32_t n) { return std::max<std::uint32_t>(n + n / 4, 1024); }

// The depth pyramid of a target of `extent` pixels: level 0 the depth itself, each level half
// the one below rounded up, to 1x1; per level its word offset, width and height; [0][3] the
// levels. Returns the words of all levels.
constexpr std::uint32_t max_pyramid_levels = PACE_CULL_PYRAMID_LEVELS;
std::uint64_t pyramid_layout(glm::uvec2 extent, glm::uvec4 (&table)[PACE_CULL_PYRAMID_LEVELS]) {
    std::uint64_t words = 0;
    std::uint32_t levels = 0;
    glm::uvec2 e = glm::max(extent, glm::uvec2(1));
    for (;; e = (e + 1u) / 2u) {
        table[levels][0] = std::uint32_t(words);
        table[levels][1] = e.x;
        table[levels][2] = e.y;
        table[levels][3] = 0;
        words += std::uint64_t(e.x) * e.y;
        if (++levels == max_pyramid_levels || (e.x == 1 && e.y == 1)) break;
    }
    table[0][3] = levels;
    return words;
}
// gpu_depth_pyramid.comp's pyramid_level, one per level above 0, stage_stride bytes apart.
struct pyramid_level {
    std::uint32_t below_at, below_width, below_height, at, width, height;
};
constexpr std::uint32_t pyramid_far = 0x3f800000u;  // 1.0f: nothing lies behind it

// What the culling of a source depends on.
struct source_facts {
    std::uint32_t size = 0;
    std::uint64_t version = 0, reorders = 0;
    const job_groups* groups = nullptr;
};
source_facts facts_of(cull_source source) {
    if (const instance_set* const* set = std::get_if<const instance_set*>(&source))
        return {(*set)->size(), (*set)->version(), (*set)->reorders(), &(*set)->groups()};
    const submission_list& list = *std::get<const submission_list*>(source);
    // A list changed may hold other transforms at the same indices: each version starts afresh.
    return {std::uint32_t(std::min<std::size_t>(list.transform_count(), ~0u)), list.version(), list.version(), &list.groups()};
}

// One dispatch of the bound program's stage (its word at stage_at in `stages`), and the barrier
// before the next reads what it wrote.
void run_stage(command_stream& s, buffer_handle stages, std::uint32_t stage, std::uint32_t groups_x,
               std::uint32_t after = access::compute_read | access::compute_write) {
    s.bind_storage({.slot = 0, .buffer = stages, .offset = std::uint64_t(stage) * stage_stride, .size = 8});
    s.dispatch({.x = groups_x, .y = 1, .z = 1});
    s.barrier({.before = access::compute_write, .after = after});
}

// The job groups a set's instances can be in (the others are prefixes of them, job_groups.hpp).
std::vector<std::uint8_t> used_groups_of(const instance_set& set, const job_groups& groups) {
    std::vector<std::uint8_t> used(groups.size(), 0);
    for (std::uint32_t l = 0; l < set.level_count(); ++l)
        for (std::uint32_t v = 0; v < set.variant_count(); ++v) used[set.group_of(l, v)] = 1;
    return used;
}

}  // namespace

// Where each array of a set's region at `base` (bytes) is, in words (instance_set::offset_of).
void gpu_culling::set_layout(set_copy& copy, std::size_t base, std::uint32_t capacity) {
    for (std::uint32_t a = 0; a < instance_set::arrays; ++a)
        copy.array_at[a] = std::uint32_t((base + instance_set::offset_of(instance_set::array(a), capacity)) / 4);
}

std::uint32_t gpu_cull_counts::visible() const {
    return std::accumulate(lod_instances.begin(), lod_instances.end(), 0u);
}

gpu_culling::~gpu_culling() {
    for (auto& [k, copy] : copies_)
        if (!copy.borrowed) release(copy.state);
    for (auto& [k, t] : targets_)
        for (buffer_handle* h : {&t.params, &t.scratch, &t.sorted, &t.sorted_back, &t.digits, &t.totals, &t.records, &t.readback})
            release(*h);
    for (auto& [k, p] : pyramids_) release(p.depths), release(p.levels);
    for (buffer_handle& h : retired_) release(h);
    release(stages_);
    if (pipeline_.valid()) (void)backend_.destroy(pipeline_);
    if (sort_pipeline_.valid()) (void)backend_.destroy(sort_pipeline_);
    if (pyramid_pipeline_.valid()) (void)backend_.destroy(pyramid_pipeline_);
}

const void* gpu_culling::id_of(cull_source source) {
    return std::visit([](auto* p) { return static_cast<const void*>(p); }, source);
}

std::string gpu_culling::refusal(cull_source source, std::uint8_t contexts) {
    const bool list = std::holds_alternative<const submission_list*>(source);
    const char* what = list ? "the list" : "the set";
    if (list) {
        const submission_list& l = *std::get<const submission_list*>(source);
        if (l.precompiled()) return "the list is precompiled: it keeps its stored order, which the CPU draws";
        if (!l.grouped()) return "the list's transforms are not grouped by job set";
    }
    const source_facts f = facts_of(source);
    if (f.size > max_instances)
        return std::string(what) + " has " + std::to_string(f.size) + " instances; GPU culling takes at most " +
               std::to_string(max_instances);
    if (f.groups->size() > max_groups)
        return std::string(what) + " has " + std::to_string(f.groups->size()) + " job groups; GPU culling takes at most " +
               std::to_string(max_groups);
    for (std::uint32_t g = 0; g < f.groups->size(); ++g)
        for (const group_job& j : f.groups->jobs(g))
            if ((j.contexts & contexts) && j.translucent)
                return std::string(what) + " draws translucent jobs in this pass, which are sorted back to front on the CPU";
    return {};
}

void gpu_culling::release(buffer_handle& h) {
    if (h.valid()) (void)backend_.destroy(h);
    h = {};
}

status gpu_culling::buffer(buffer_handle& h, const std::string& name, std::uint64_t bytes, buffer_usage usage) {
    release(h);
    auto made = backend_.create_buffer({.name = name, .kind = buffer_kind::storage, .usage = usage, .size = std::size_t(bytes)});
    if (!made) return made.err();
    h = *made;
    return {};
}

status gpu_culling::ensure_shared() {
    if (pipeline_.valid()) return {};
    std::vector<std::byte> stages(sort_stage_at(sort_passes, 0));
    for (std::uint32_t s = 0; s < cull_stages; ++s) std::memcpy(stages.data() + s * stage_stride, &s, 4);
    for (std::uint32_t pass = 0; pass < sort_passes; ++pass)
        for (std::uint32_t s = 0; s < sort_stages; ++s) {
            const std::uint32_t words[2] = {s, 8 * pass};
            std::memcpy(stages.data() + sort_stage_at(pass, s), words, sizeof words);
        }
    auto b = backend_.create_buffer({.name = "pace.gpu_cull.stages", .kind = buffer_kind::storage,
                                     .usage = buffer_usage::static_write_only, .initial_data = stages});
    if (!b) return b.err();
    stages_ = *b;
    auto p = backend_.create_compute_pipeline({.name = "pace.gpu_cull", .program = "gpu_cull"});
    if (!p) return p.err();
    pipeline_ = *p;
    auto sort = backend_.create_compute_pipeline({.name = "pace.gpu_sort", .program = "gpu_sort"});
    if (!sort) return sort.err();
    sort_pipeline_ = *sort;
    auto pyramid = backend_.create_compute_pipeline({.name = "pace.gpu_depth_pyramid", .program = "gpu_depth_pyramid"});
    if (!pyramid) return pyramid.err();
    pyramid_pipeline_ = *pyramid;
    return {};
}

status gpu_culling::ensure_pyramid(std::uint8_t pass, glm::uvec2 extent) {
    pyramid& p = pyramids_[pass];
    if (p.depths.valid() && p.extent == extent) return {};
    glm::uvec4 table[PACE_CULL_PYRAMID_LEVELS];
    const std::uint64_t words = pyramid_layout(extent, table);
    const std::string name = "pace.gpu_cull.pass" + std::to_string(pass) + ".pyramid";
    if (status st = buffer(p.depths, name, words * 4); !st) return st;
    const std::uint32_t count = table[0][3];
    std::vector<std::byte> levels(std::size_t(count) * stage_stride);
    for (std::uint32_t l = 1; l < count; ++l) {
        const pyramid_level r{table[l - 1][0], table[l - 1][1], table[l - 1][2], table[l][0], table[l][1], table[l][2]};
        std::memcpy(levels.data() + std::size_t(l) * stage_stride, &r, sizeof r);
    }
    release(p.levels);
    auto made = backend_.create_buffer({.name = name + ".levels", .kind = buffer_kind::storage,
                                        .usage = buffer_usage::static_write_only, .initial_data = levels});
    if (!made) return made.err();
    p.levels = *made;
    p.extent = extent;
    return {};
}

status gpu_culling::build_pyramid(frame_context& ctx, render_target_handle target, glm::uvec2 extent) {
    if (status st = ensure_shared(); !st) return st;
    if (status st = ensure_pyramid(ctx.pass_index, extent); !st) return st;
    pyramid& p = pyramids_[ctx.pass_index];
    if (p.frame == ctx.frame_index) return {};
    p.frame = ctx.frame_index;
    glm::uvec4 table[PACE_CULL_PYRAMID_LEVELS];
    pyramid_layout(extent, table);
    command_stream& s = ctx.stream;
    // Level 0 all far first: were the depth not copied (a target copy_depth refuses), nothing
    // would be hidden. The previous frame's tests read the pyramid before it is rewritten.
    s.barrier({.before = access::compute_read, .after = access::transfer});
    s.fill_buffer({.buffer = p.depths, .offset = 0, .size = std::uint64_t(extent.x) * extent.y * 4, .value = pyramid_far});
    s.barrier({.before = access::transfer, .after = access::transfer});
    s.copy_depth({.target = target, .buffer = p.depths, .offset = 0});
    s.barrier({.before = access::transfer, .after = access::compute_read | access::compute_write});
    s.bind_compute_pipeline({.pipeline = pyramid_pipeline_});
    s.bind_storage({.slot = 1, .buffer = p.depths, .offset = 0, .size = 0});
    for (std::uint32_t l = 1; l < table[0][3]; ++l) {
        s.bind_storage({.slot = 0, .buffer = p.levels, .offset = std::uint64_t(l) * stage_stride, .size = sizeof(pyramid_level)});
        s.dispatch({.x = (table[l][1] + 7) / 8, .y = (table[l][2] + 7) / 8, .z = 1});
        s.barrier({.before = access::compute_write, .after = access::compute_read | access::compute_write});
    }
    return {};
}

status gpu_culling::make_current(frame_context& ctx, cull_source source, set_copy& copy) {
    if (copy.valid && copy.frame == ctx.frame_index) return {};
    const source_facts f = facts_of(source);
    const std::uint32_t n = f.size;
    copy.frame = ctx.frame_index;
    const instance_set* placed_set = std::holds_alternative<const instance_set*>(source) ? std::get<const instance_set*>(source) : nullptr;
    if (placed_set && placed_ && placed_set->placed()) {
        const instance_set::storage at = placed_set->settled();
        if (const std::optional<buffer_handle> placed = placed_->buffer_of(at.block)) {
            // Placed: the frame's region of the set's own block, read where the application wrote it.
            if (!copy.borrowed) release(copy.state);
            copy.state = *placed;
            copy.borrowed = true;
            copy.capacity = at.capacity;
            copy.state_offset = at.region_offset;  // bound alone: each binding one region
            copy.state_bytes = instance_set::region_bytes(at.capacity);
            set_layout(copy, 0, at.capacity);
            if (!copy.valid) copy.used_groups = used_groups_of(*placed_set, *f.groups);
            copy.version = f.version;
            copy.valid = true;
            return {};
        }
    }
    if (copy.borrowed) copy = {.frame = ctx.frame_index};  // the set left device memory: a copy of its own again
    const bool stale = !copy.valid || copy.version != f.version;
    if (!stale) return {};
    command_stream& s = ctx.stream;
    auto upload = [&](std::uint32_t at, std::span<const std::byte> bytes) {  // padded to whole words
        if (bytes.empty()) return;
        const auto [data, out] = s.allocate_data((bytes.size() + 3) / 4 * 4);
        std::memcpy(out, bytes.data(), bytes.size());
        std::memset(out + bytes.size(), 0, data.size - bytes.size());
        s.update_buffer({.buffer = copy.state, .offset = std::uint64_t(at) * 4, .data = data});
    };
    if (const submission_list* const* l = std::get_if<const submission_list*>(&source)) {
        // A list: its records (16 words each), its spheres' x, y, z and r, its transforms' groups.
        const submission_list& list = **l;
        if (n > copy.capacity || !copy.state.valid()) {
            const std::uint32_t cap = grown(n);
            if (status st = buffer(copy.state, "pace.gpu_cull.list", std::uint64_t(cap) * 4 * 21); !st) return st;
            copy.capacity = cap;
        }
        copy.list_records_at = 0;
        copy.list_spheres_at = 16 * n;  // x, then y, z and r n words apart
        copy.list_groups_at = 20 * n;
        static_assert(sizeof(instance_record) == 16 * 4);
        upload(copy.list_records_at, std::as_bytes(list.records()));
        upload(copy.list_spheres_at, std::as_bytes(list.sphere_x()));
        upload(copy.list_spheres_at + n, std::as_bytes(list.sphere_y()));
        upload(copy.list_spheres_at + 2 * n, std::as_bytes(list.sphere_z()));
        upload(copy.list_spheres_at + 3 * n, std::as_bytes(list.sphere_r()));
        upload(copy.list_groups_at, std::as_bytes(list.transform_groups()));
        copy.used_groups.assign(f.groups->size(), 0);
        for (std::uint32_t g : list.transform_groups()) copy.used_groups[g] = 1;
        copy.version = f.version;
        copy.valid = true;
        return {};
    }
    const instance_set& set = *std::get<const instance_set*>(source);
    // One buffer of words: the set's arrays (instance_arrays.h) as a region of the set lays them.
    if (n > copy.capacity || !copy.state.valid()) {
        const std::uint32_t cap = grown(n);
        if (status s = buffer(copy.state, "pace.gpu_cull.state", instance_set::region_bytes(cap)); !s) return s;
        copy.capacity = cap;
    }
    set_layout(copy, 0, n);  // the set's own layout, packed for n instances
#define PACE_UPLOAD_ARRAY(name, plural, bytes) upload(copy.array_at[instance_set::name], std::as_bytes(set.plural()));
    PACE_INSTANCE_ARRAYS(PACE_UPLOAD_ARRAY)
#undef PACE_UPLOAD_ARRAY
    copy.used_groups = used_groups_of(set, *f.groups);
    copy.version = set.version();
    copy.valid = true;
    return {};
}

status gpu_culling::make_target(frame_context& ctx, cull_source source, target& t) {
    const source_facts f = facts_of(source);
    const std::uint32_t n = f.size;
    const std::string name = "pace.gpu_cull.pass" + std::to_string(ctx.pass_index);
    command_stream& s = ctx.stream;
    if (n > t.capacity || !t.records.valid()) {
        // The levels drawn last lead the scratch: a larger one keeps those of the instances it had.
        const std::uint32_t cap = grown(n), workgroups = workgroups_of(cap);
        buffer_handle old = std::exchange(t.scratch, {});
        if (status st = buffer(t.scratch, name + ".scratch", (3 * std::uint64_t(cap) + workgroups) * 4); !st) return st;
        s.fill_buffer({.buffer = t.scratch, .offset = 0, .size = std::uint64_t(cap) * 4, .value = no_class});
        // Nothing seen yet: the first frame with occlusion draws everything late.
        s.fill_buffer({.buffer = t.scratch, .offset = (2 * std::uint64_t(cap) + workgroups) * 4, .size = std::uint64_t(cap) * 4, .value = 0});
        if (!old.valid()) t.reorders = f.reorders;  // a first buffer starts afresh already
        if (old.valid() && t.count > 0) {
            s.barrier({.before = access::transfer, .after = access::transfer});
            s.copy_buffer({.source = old, .source_offset = 0, .destination = t.scratch, .destination_offset = 0,
                           .size = std::uint64_t(std::min(t.count, n)) * 4});
        }
        retired_.push_back(old);  // this frame's stream copies from it: released in a later frame
        if (status st = buffer(t.sorted, name + ".sorted", std::uint64_t(cap) * 8); !st) return st;
        if (status st = buffer(t.sorted_back, name + ".sorting", std::uint64_t(cap) * 8); !st) return st;
        if (status st = buffer(t.digits, name + ".digits", std::uint64_t(workgroups) * 256 * 4); !st) return st;
        if (status st = buffer(t.records, name + ".records", std::uint64_t(cap) * instance_stride); !st) return st;
        t.capacity = cap;
    }
    if (t.reorders != f.reorders) {  // instances moved: the levels drawn and visibility are no one's now
        s.fill_buffer({.buffer = t.scratch, .offset = 0, .size = std::uint64_t(t.capacity) * 4, .value = no_class});
        const std::uint64_t visibility_at = 2 * std::uint64_t(t.capacity) + workgroups_of(t.capacity);
        s.fill_buffer({.buffer = t.scratch, .offset = visibility_at * 4, .size = std::uint64_t(t.capacity) * 4, .value = 0});
        t.reorders = f.reorders;
    }
    if (!t.readback.valid()) {
        t.regions = backend_.frame_latency() + 1;
        if (status st = buffer(t.readback, name + ".counters", counters_bytes * t.regions, buffer_usage::mapped); !st) return st;
        t.region_frame.assign(t.regions, ~0ull);
    }
    return {};
}

status gpu_culling::cull(frame_context& ctx, cull_source source, const gpu_cull_view& view) {
    if (ctx.frame_index != frame_) {  // buffers retired in earlier frames are no stream's now
        for (buffer_handle& h : retired_) release(h);
        retired_.clear();
        frame_ = ctx.frame_index;
    }
    target& t = targets_[{ctx.pass_index, id_of(source)}];
    t.ready = false;
    const source_facts f = facts_of(source);
    const std::uint32_t n = f.size;
    if (n == 0) return {};
    if (status st = ensure_shared(); !st) return st;
    command_stream& s = ctx.stream;
    // What the previous frames read and wrote is done before this one rewrites it.
    s.barrier({.before = access::compute_read | access::compute_write | access::indirect | access::vertex_input |
                         access::transfer,
               .after = access::transfer | access::compute_read | access::compute_write});
    set_copy& copy = copies_[id_of(source)];
    if (status st = make_current(ctx, source, copy); !st) return st;
    if (status st = make_target(ctx, source, t); !st) return st;

    // The jobs this pass draws, by material then mesh, each with its group's instances.
    const job_groups& groups = *f.groups;
    t.jobs.clear();
    t.contexts = view.contexts;
    for (std::uint32_t g = 0; g < groups.size(); ++g)
        if (g < copy.used_groups.size() && copy.used_groups[g])
            for (const group_job& j : groups.jobs(g))
                if (j.contexts & view.contexts) t.jobs.push_back({j, g});
    std::stable_sort(t.jobs.begin(), t.jobs.end(), [](const draw_job& a, const draw_job& b) {
        if (a.job.material_key != b.job.material_key) return a.job.material_key < b.job.material_key;
        return a.job.mesh.index < b.job.mesh.index;
    });
    const auto draws = static_cast<std::uint32_t>(t.jobs.size());
    if (draws > t.draw_capacity || !t.totals.valid()) {
        const std::uint32_t cap = std::max<std::uint32_t>(draws, 16);
        const std::string name = "pace.gpu_cull.pass" + std::to_string(ctx.pass_index) + ".totals";
        if (status st = buffer(t.totals, name, arguments_at + std::uint64_t(cap) * sizeof(draw_indexed_arguments)); !st) return st;
        t.draw_capacity = cap;
    }
    buffer_handle depths = t.scratch;  // bound, not read, without occlusion
    if (view.occlusion) {
        if (status st = ensure_pyramid(ctx.pass_index, view.extent); !st) return st;
        depths = pyramids_[ctx.pass_index].depths;
    }

    // The parameters: the view, the model, and the tables of groups and draws.
    cull_params p{};
    for (int k = 0; k < 6; ++k) p.planes[k] = glm::vec4(view.planes[k].normal, view.planes[k].d);
    p.eye = glm::vec4(view.eye, 1.0f);
    const instance_set* set = std::holds_alternative<const instance_set*>(source) ? std::get<const instance_set*>(source) : nullptr;
    const lod_thresholds th = set ? set->thresholds() : lod_thresholds{};
    if (set) p.bounds = glm::vec4(set->bounds().center, set->bounds().radius);
    p.lod = glm::vec4(view.lod_scale, view.perspective ? 1.0f : 0.0f, th.hysteresis, view.inv_far);
    for (std::uint32_t l = 0; l < max_lod_levels; ++l) p.thresholds[l / 4][l % 4] = th.min_pixels[l];
    p.count = n;
    p.groups = groups.size();
    p.variants = set ? set->variant_count() : 1;
    p.levels = set ? set->level_count() : 1;
    p.draws = draws;
    p.capacity = t.capacity;
    p.flags = (set ? (set->lod && view.lod_scale > 0.0f ? PACE_CULL_FLAG_LOD : 0u) | (set->show_levels ? PACE_CULL_FLAG_SHOW_LEVELS : 0u)
                   : PACE_CULL_FLAG_LIST) |
              (view.occlusion ? PACE_CULL_FLAG_OCCLUSION : 0u);
    p.view_projection = view.view_projection;
    pyramid_layout(view.extent, p.pyramid);
#define PACE_ARRAY_AT(name, plural, bytes) p.name##_at = copy.array_at[instance_set::name];
    PACE_INSTANCE_ARRAYS(PACE_ARRAY_AT)
#undef PACE_ARRAY_AT
    p.list_records_at = copy.list_records_at;
    p.list_spheres_at = copy.list_spheres_at;
    p.list_groups_at = copy.list_groups_at;
    for (std::uint32_t l = 0; l < max_lod_levels; ++l) p.level_colors[l] = instance_set::level_color(l);
    scratch_.clear();
    p.group_of_at = 0;
    if (set)
        for (std::uint32_t l = 0; l < p.levels; ++l)
            for (std::uint32_t v = 0; v < p.variants; ++v) scratch_.push_back(set->group_of(l, v));
    p.draw_table_at = static_cast<std::uint32_t>(scratch_.size());
    const scene_database& scene = ctx.scene;
    for (const draw_job& d : t.jobs) {
        const mesh* m = scene.get(d.job.mesh);
        const bool live = m && d.job.submesh < m->submeshes.size();
        const submesh sm = live ? m->submeshes[d.job.submesh] : submesh{};
        scratch_.insert(scratch_.end(), {d.group, live ? sm.index_count : 0u, sm.first_index, std::uint32_t(sm.base_vertex)});
    }
    const std::size_t params_bytes = sizeof(cull_params) + scratch_.size() * 4;
    if (params_bytes > t.params_capacity || !t.params.valid()) {
        if (status st = buffer(t.params, "pace.gpu_cull.params", params_bytes); !st) return st;
        t.params_capacity = params_bytes;
    }
    const auto [params_data, out] = s.allocate_data(params_bytes);  // written in place, once
    std::memcpy(out, &p, sizeof p);
    if (!scratch_.empty()) std::memcpy(out + sizeof p, scratch_.data(), scratch_.size() * 4);  // none: a list drawing nothing here
    s.update_buffer({.buffer = t.params, .offset = 0, .data = params_data});
    s.fill_buffer({.buffer = t.totals, .offset = 0, .size = 0, .value = 0});
    s.barrier({.before = access::transfer, .after = access::compute_read | access::compute_write});

    // Classify; then scan, compact, sort by (group, depth), the draws' arguments and the records.
    const std::uint32_t workgroups = workgroups_of(n);
    bind_cull(s, t, copy, depths);
    run_stage(s, stages_, classify, workgroups);
    sort_and_gather(s, t, copy, depths, compact, workgroups);
    t.count = n;
    t.occlusion = view.occlusion;
    t.ready = true;
    take_late_counts(ctx, t);  // before this frame's copy may take their region
    if (!t.occlusion) read_back(ctx, t);  // with occlusion, after the late culling
    return {};
}

status gpu_culling::cull_late(frame_context& ctx, cull_source source) {
    const auto found = targets_.find({ctx.pass_index, id_of(source)});
    if (found == targets_.end() || !found->second.ready || !found->second.occlusion) return {};
    target& t = found->second;
    const auto c = copies_.find(id_of(source));
    const auto p = pyramids_.find(ctx.pass_index);
    if (c == copies_.end() || p == pyramids_.end() || p->second.frame != ctx.frame_index)
        return make_error(log_code::invalid_argument, "gpu_culling: cull_late before cull and build_pyramid in this pass");
    command_stream& s = ctx.stream;
    // The early draws read the arguments and records the late culling rewrites.
    s.barrier({.before = access::indirect | access::vertex_input, .after = access::compute_read | access::compute_write});
    const std::uint32_t workgroups = workgroups_of(t.count);
    bind_cull(s, t, c->second, p->second.depths);
    run_stage(s, stages_, occlusion_test, workgroups);
    sort_and_gather(s, t, c->second, p->second.depths, compact_late, workgroups);
    t.occlusion = false;
    read_back(ctx, t);
    return {};
}

void gpu_culling::bind_cull(command_stream& s, const target& t, const set_copy& state, buffer_handle depths) const {
    s.bind_compute_pipeline({.pipeline = pipeline_});
    const buffer_handle slots[8] = {stages_, t.params, state.state, t.scratch, t.sorted, t.totals, depths, t.records};
    for (std::uint32_t k = 1; k < 8; ++k)
        s.bind_storage({.slot = k, .buffer = slots[k], .offset = k == 2 ? state.state_offset : 0, .size = k == 2 ? state.state_bytes : 0});
}

void gpu_culling::sort_and_gather(command_stream& s, const target& t, const set_copy& state, buffer_handle depths,
                                  std::uint32_t compact_stage, std::uint32_t workgroups) const {
    run_stage(s, stages_, scan, 1);
    run_stage(s, stages_, compact_stage, workgroups);
    s.bind_compute_pipeline({.pipeline = sort_pipeline_});
    s.bind_storage({.slot = 3, .buffer = t.digits, .offset = 0, .size = 0});
    s.bind_storage({.slot = 4, .buffer = t.totals, .offset = sort_at, .size = 0});
    for (std::uint32_t pass = 0; pass < sort_passes; ++pass) {  // sorted -> back -> sorted -> back -> sorted
        s.bind_storage({.slot = 1, .buffer = pass % 2 ? t.sorted_back : t.sorted, .offset = 0, .size = 0});
        s.bind_storage({.slot = 2, .buffer = pass % 2 ? t.sorted : t.sorted_back, .offset = 0, .size = 0});
        const std::uint32_t groups_x[sort_stages] = {workgroups, 256, 1, workgroups};  // histogram, scan, totals, scatter
        for (std::uint32_t stage = 0; stage < sort_stages; ++stage) {
            s.bind_storage({.slot = 0, .buffer = stages_, .offset = sort_stage_at(pass, stage), .size = 8});
            s.dispatch({.x = groups_x[stage], .y = 1, .z = 1});
            s.barrier({.before = access::compute_write, .after = access::compute_read | access::compute_write});
        }
    }
    bind_cull(s, t, state, depths);
    run_stage(s, stages_, arguments, 1);
    run_stage(s, stages_, gather, workgroups, access::indirect | access::vertex_input | access::transfer);
}

void gpu_culling::take_late_counts(const frame_context& ctx, target& t) const {
    // Those of the frame frame_latency() + 1 before this one are done (this frame's execute has
    // not returned yet).
    const std::uint64_t lag = std::uint64_t(backend_.frame_latency()) + 1;
    if (ctx.frame_index < lag) return;
    const gpu_cull_counts late = read_counts(t, ctx.frame_index - lag, false);
    if (late.valid) t.late = late;
}

void gpu_culling::read_back(frame_context& ctx, target& t) {
    // The counters, into this frame's region of the mapped buffer.
    command_stream& s = ctx.stream;
    const std::uint32_t region = std::uint32_t(ctx.frame_index % t.regions);
    s.copy_buffer({.source = t.totals, .source_offset = 0, .destination = t.readback,
                   .destination_offset = region * counters_bytes, .size = counters_bytes});
    s.barrier({.before = access::transfer, .after = access::host_read});
    t.region_frame[region] = ctx.frame_index;
    t.latest = ctx.frame_index;
}

void gpu_culling::draw(frame_context& ctx, std::span<const cull_source> sources, queue_stats& stats) const {
    // Every source's jobs in the CPU path's order of opaque keys: material, then geometry, then
    // submission order (the sources in order, lists before sets), so that where two surfaces
    // meet at one depth the one drawn first is the one the CPU draws first.
    struct entry {
        std::uint16_t material_key;
        std::uint32_t geometry;
        const target* t;
        std::uint32_t draw;
    };
    std::vector<entry> order;
    for (const cull_source& source : sources) {
        const auto found = targets_.find({ctx.pass_index, id_of(source)});
        if (found == targets_.end() || !found->second.ready) continue;
        const target& t = found->second;
        for (std::uint32_t d = 0; d < t.jobs.size(); ++d)
            order.push_back({t.jobs[d].job.material_key, sort_key::geometry_of(t.jobs[d].job.mesh.index, t.jobs[d].job.submesh), &t, d});
    }
    std::stable_sort(order.begin(), order.end(), [](const entry& a, const entry& b) {
        return a.material_key != b.material_key ? a.material_key < b.material_key : a.geometry < b.geometry;
    });
    command_stream& s = ctx.stream;
    bound_state bound;
    const target* records = nullptr;  // whose records are bound
    for (const entry& e : order) {
        const group_job& j = e.t->jobs[e.draw].job;
        const mesh* m = ctx.scene.get(j.mesh);
        const material* mat = ctx.scene.get(j.material);
        if (!m || !mat || j.submesh >= m->submeshes.size()) {
            log(log_level::error, log_code::stale_handle, "gpu_culling: a job's mesh or material is gone; draw skipped");
            continue;
        }
        if (records != e.t) {
            s.bind_instances({.buffer = e.t->records, .offset = 0});
            records = e.t;
        }
        for (const material_pass& mp : mat->passes) {
            if (!(material_context::bit(mp.context) & e.t->contexts)) continue;  // the pass's, as the CPU path
            stats.binds_skipped += bound.bind(s, mp, *m);
            s.draw_indexed_indirect({.buffer = e.t->totals, .offset = arguments_at + std::uint64_t(e.draw) * sizeof(draw_indexed_arguments),
                                     .draw_count = 1, .stride = 0});
            ++stats.batches;
        }
    }
}

gpu_cull_counts gpu_culling::counts(std::uint8_t pass, cull_source source, bool finished) const {
    const auto found = targets_.find({pass, id_of(source)});
    if (found == targets_.end()) return {};
    const target& t = found->second;
    return finished ? read_counts(t, t.latest, true) : t.late;
}

gpu_cull_counts gpu_culling::read_counts(const target& t, std::uint64_t frame, bool finished) const {
    gpu_cull_counts out;
    if (!t.readback.valid() || frame == ~0ull) return out;
    const std::uint32_t region = std::uint32_t(frame % t.regions);
    if (t.region_frame[region] != frame) return out;
    cull_counters c;
    if (finished) {
        // Read through the device: a GL on Vulkan (zink) does not show the mapping the copy
        // wrote when the frame has only just finished.
        if (status st = backend_.read_buffer_into(t.readback, std::uint64_t(region) * counters_bytes,
                                                  std::as_writable_bytes(std::span(&c, 1)));
            !st)
            return out;
    } else {
        auto memory = backend_.map_buffer(t.readback);
        if (!memory) return out;
        std::memcpy(&c, memory->data() + region * counters_bytes, sizeof c);
    }
    out.valid = true;
    out.frame = frame;
    std::copy(c.level_counts, c.level_counts + max_lod_levels, out.lod_instances.begin());
    out.culled = c.culled;
    out.occluded = c.occluded;
    return out;
}

}  // namespace pace
