// GPU culling (renderer::set_culling(culling_mode::gpu)): a crowd culled, given its LOD levels,
// compacted and sorted on the device, and drawn with indirect draws, so the CPU does no work per
// instance. For each render pass and each instance set or submission list it draws (a
// cull_source), outside the pass, the built-in program gpu_cull (shaders/gpu_cull.comp)
// classifies every instance (its sphere against the frustum, its level with the hysteresis of
// the level it drew last, its job group, its depth), scans the counts per workgroup and compacts
// the kept ones in index order; gpu_sort (shaders/gpu_sort.comp) sorts them by (group, depth),
// ties in index order: the CPU path's order; gpu_cull then writes every job's indirect arguments
// and gathers the records. Inside the pass each job is one draw_indexed_indirect, all sources'
// jobs in the CPU path's key order: the commands a frame records do not depend on the instance
// count.
//
// The device holds a copy of the source's arrays (a set's positions, rotations, ...; a list's
// records and spheres), renewed in any frame whose version differs from the copy's
// (instance_set::version, submission_list::version): a crowd that stands or plays its animations
// by the clock costs nothing per frame; one that moves copies its arrays once a frame, unless the
// set is placed in device memory (renderer::place_on_device): then the programs read its arrays
// where the application wrote them, the frame's region, and nothing is copied.
//
// Everything the CPU path computes for an instance (render_queue.cpp: the sphere, the frustum
// test, the projected size and level, the depth; instance_record.hpp: the record) the programs
// compute in the same order without fused operations, so both cull the same instances, draw them
// in the same order and write the same records. Sources whose jobs in a pass are translucent
// (drawn back to front), precompiled lists and lists of ungrouped transforms stay on the CPU path
// (refusal()).
//
// The counters (instances visible per level, culled by the frustum, hidden by occlusion) are
// copied into a mapped buffer and read frame_latency() frames later, without a wait.
//
// Occlusion culling (renderer::set_occlusion, gpu_cull_view::occlusion), in two phases as in
// niagara: cull() keeps the instances in the frustum that were visible in the previous frame and
// the pass draws them (the early draws, with everything the CPU draws there); build_pyramid()
// copies the pass's depth and reduces it to a pyramid of farthest depths (gpu_depth_pyramid.comp);
// cull_late() tests every instance in the frustum by the bounds of its sphere against the
// pyramid, marks which are visible for the next frame, and keeps those visible now and not drawn
// early, which a second pass over the same target (loading its colour and depth) draws: the late
// draws. Nothing is hidden unless it lies behind the farthest depth over every pixel it could
// cover, and later draws only bring depth nearer, so the image is the one without occlusion.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "pace/device/backend.hpp"
#include "pace/frame/gpu_cull_counts.hpp"
#include "pace/frame/cull_grid.hpp"
#include "device_instance_memory.hpp"
#include "pace/frame/instance_set.hpp"
#include "pace/frame/render_pass.hpp"
#include "pace/frame/submission_list.hpp"

namespace pace {

// What a pass culls a set with: the CPU path's own values (render_queue::begin).
struct gpu_cull_view {
    frustum_planes planes{};
    glm::vec3 eye{0.0f};
    float lod_scale = 0.0f;  // projected diameter in pixels per unit of radius (over the distance)
    bool perspective = true;
    float inv_far = 0.0f;       // 1 / the far plane: depth over it orders the draws
    std::uint8_t contexts = 0;  // material contexts the pass draws
    // Occlusion culling in two phases (cull, build_pyramid, cull_late): the pass's camera and the
    // size of its target, whose depth the pyramid is built from.
    bool occlusion = false;
    glm::mat4 view_projection{1.0f};
    glm::uvec2 extent{0};
};


class gpu_culling {
public:
    // Workgroup size of gpu_cull.comp, and the job groups one set may have there.
    static constexpr std::uint32_t workgroup = 64;
    static constexpr std::uint32_t max_groups = 256;
    static constexpr std::uint32_t max_instances = max_dispatch_groups * workgroup;  // 4,194,240

    explicit gpu_culling(backend& b) : backend_(b) {}
    ~gpu_culling();
    gpu_culling(const gpu_culling&) = delete;
    gpu_culling& operator=(const gpu_culling&) = delete;

    // Where placed sets are (renderer::place_on_device): their arrays are read in place.
    void use_placed(const device_instance_memory* memory) { placed_ = memory; }

    // Why the source cannot be culled on the GPU in a pass drawing `contexts` (empty: it can). A
    // precompiled list keeps its stored order, and a list whose transforms are not grouped by job
    // set has no job groups to draw by: both stay on the CPU.
    static std::string refusal(cull_source source, std::uint8_t contexts);

    // Outside a pass: renews the device's copy of the set's arrays if the set changed since, then
    // records the culling of the set for the pass into ctx.stream. An error (a buffer that could
    // not be made) leaves the set undrawn in this pass.
    status cull(frame_context& ctx, cull_source source, const gpu_cull_view& view);
    // With view.occlusion, after the pass's early draws: the pyramid of its target's depth
    // (depth32f, one sample; where the depth cannot be copied the pyramid is all far, and
    // nothing is hidden), once per pass and frame, then for each set the late culling.
    status build_pyramid(frame_context& ctx, render_target_handle target, glm::uvec2 extent);
    status cull_late(frame_context& ctx, cull_source source);
    // Inside the pass, after cull() (the early draws with occlusion) or cull_late() (the late
    // ones): the binds and indirect draws of the sources' jobs, all in the CPU path's order of
    // opaque keys (material, geometry, submission); adds the draws to `stats`.
    void draw(frame_context& ctx, std::span<const cull_source> sources, queue_stats& stats) const;
    // The counters of (pass, set) from the latest frame known done when this frame was culled
    // (frame_latency() + 1 before it); with `finished` (after backend::finish()), this frame's.
    gpu_cull_counts counts(std::uint8_t pass, cull_source source, bool finished = false) const;

private:
    struct set_copy {  // the device's copy of a set's arrays (a list's: records, spheres, groups)
        buffer_handle state{};
        std::uint32_t capacity = 0;  // instances it holds room for
        std::uint64_t version = 0;
        std::uint64_t frame = ~0ull;  // the frame it was last made current in
        bool valid = false;
        bool borrowed = false;  // state is a placed set's block, not the copy's own
        std::uint64_t state_offset = 0, state_bytes = 0;  // the range bound (0 bytes: all of it)
        std::uint32_t array_at[instance_set::arrays]{};  // a set's: where each array is, in words
        std::uint32_t list_records_at = 0, list_spheres_at = 0, list_groups_at = 0;  // a list's
        // The job groups an instance can be in (the others are prefixes of them, job_groups.hpp).
        std::vector<std::uint8_t> used_groups{};
    };
    struct draw_job {  // one job a pass draws, with the record of its arguments
        group_job job;
        std::uint32_t group = 0;
    };
    struct target {  // one pass's culling of one set
        // totals: the counters, the sort's totals and the draws' arguments.
        buffer_handle params, scratch, sorted, sorted_back, digits, totals, records, readback;
        std::uint32_t capacity = 0, draw_capacity = 0;
        std::size_t params_capacity = 0;
        std::uint32_t count = 0;  // instances culled in the latest frame
        std::uint64_t reorders = 0;
        std::vector<draw_job> jobs;
        std::uint8_t contexts = 0;  // the material contexts the pass draws
        std::uint32_t regions = 0;
        std::vector<std::uint64_t> region_frame;  // the frame each readback region holds, ~0: none
        std::uint64_t latest = ~0ull;  // the latest frame culled
        gpu_cull_counts late;          // the latest counters known done
        bool ready = false;  // culled this frame: draw() draws it
        bool occlusion = false;  // culled early this frame: cull_late() culls the rest
    };
    struct pyramid {  // a pass's depth pyramid
        buffer_handle depths, levels;  // the levels' depths; each level's dispatch record
        glm::uvec2 extent{0};
        std::uint64_t frame = ~0ull;  // the frame it was built in
    };
    using key = std::pair<std::uint8_t, const void*>;
    static const void* id_of(cull_source source);

    status ensure_shared();
    status ensure_pyramid(std::uint8_t pass, glm::uvec2 extent);
    // gpu_cull's pipeline and buffers bound for a (pass, set): slots 1 to 7.
    void bind_cull(command_stream& s, const target& t, const set_copy& state, buffer_handle depths) const;
    // Scan, compact (stage `compact`), sort, arguments and records, after a classification.
    void sort_and_gather(command_stream& s, const target& t, const set_copy& state, buffer_handle depths,
                         std::uint32_t compact, std::uint32_t workgroups) const;
    void take_late_counts(const frame_context& ctx, target& t) const;  // the latest known done
    void read_back(frame_context& ctx, target& t);  // this frame's counters copied out
    status make_current(frame_context& ctx, cull_source source, set_copy& copy);
    static void set_layout(set_copy& copy, std::size_t base, std::uint32_t capacity);
    status make_target(frame_context& ctx, cull_source source, target& t);
    // `finished`: the frame has just been waited for (read through the device, not the mapping).
    gpu_cull_counts read_counts(const target& t, std::uint64_t frame, bool finished) const;
    status buffer(buffer_handle& h, const std::string& name, std::uint64_t bytes, buffer_usage usage = buffer_usage::static_);
    void release(buffer_handle& h);

    backend& backend_;
    const device_instance_memory* placed_ = nullptr;
    pipeline_handle pipeline_, sort_pipeline_, pyramid_pipeline_;
    buffer_handle stages_;  // the stage word of each dispatch, 256 bytes apart
    std::map<const void*, set_copy> copies_;
    std::map<key, target> targets_;
    std::map<std::uint8_t, pyramid> pyramids_;
    std::vector<buffer_handle> retired_;  // replaced while a stream still named them
    std::uint64_t frame_ = ~0ull;         // the frame culled last
    std::vector<std::uint32_t> scratch_;
};

}  // namespace pace
