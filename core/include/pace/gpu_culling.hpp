// GPU culling (renderer::set_culling(culling_mode::gpu)): a crowd culled, given its LOD levels
// and compacted on the device, and drawn with indirect draws, so the CPU does no work per
// instance. For each render pass that draws an instance set, the built-in program gpu_cull
// (shaders/gpu_cull.comp) runs three dispatches outside the pass: classify (each instance's
// sphere against the frustum, its level with the hysteresis of the level it drew last, its job
// group, counts per workgroup), scan (where each workgroup's instances of each group go, and the
// indirect arguments of every job) and scatter (each kept instance's record built from the
// set's arrays, in index order within its group whatever order the GPU ran it in). Inside the
// pass the jobs are drawn with one draw_indexed_indirect each: the commands a frame records do
// not depend on the instance count.
//
// The device holds a copy of the set's arrays, renewed in any frame whose set version differs
// from the copy's (instance_set::version): a crowd that stands or plays its animations by the
// clock costs nothing per frame; one that moves copies its arrays once a frame for every pass.
//
// Everything the CPU path computes for an instance (render_queue.cpp: the sphere, the frustum
// test, the projected size and level; instance_record.hpp: the record) the program computes in
// the same order without fused operations, so both cull the same instances and write the same
// records. Within a draw the instances come in index order, where the CPU draws them front to
// back: opaque images are the same unless two surfaces meet at exactly the same depth. Sets
// whose jobs in a pass are translucent (drawn back to front) stay on the CPU path (refusal()).
//
// The counters (instances visible per level, culled by the frustum) are copied into a mapped
// buffer and read frame_latency() frames later, without a wait.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "pace/backend.hpp"
#include "pace/cull_grid.hpp"
#include "pace/instance_set.hpp"
#include "pace/render_pass.hpp"

namespace pace {

// What a pass culls a set with: the CPU path's own values (render_queue::begin).
struct gpu_cull_view {
    frustum_planes planes{};
    glm::vec3 eye{0.0f};
    float lod_scale = 0.0f;  // projected diameter in pixels per unit of radius (over the distance)
    bool perspective = true;
    float inv_far = 0.0f;       // 1 / the far plane: depth over it orders the draws
    std::uint8_t contexts = 0;  // material contexts the pass draws
};

// A frame's counters for one pass and set.
struct gpu_cull_counts {
    bool valid = false;       // false until a frame with them is known done
    std::uint64_t frame = 0;  // the frame they are of
    std::array<std::uint32_t, max_lod_levels> lod_instances{};  // visible, per level
    std::uint32_t culled = 0;                                   // outside the frustum
    std::uint32_t visible() const;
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

    // Why the set cannot be culled on the GPU in a pass drawing `contexts` (empty: it can).
    static std::string refusal(const instance_set& set, std::uint8_t contexts);

    // Outside a pass: renews the device's copy of the set's arrays if the set changed since, then
    // records the culling of the set for the pass into ctx.stream. An error (a buffer that could
    // not be made) leaves the set undrawn in this pass.
    status cull(frame_context& ctx, const instance_set& set, const gpu_cull_view& view);
    // Inside the pass, after cull(): the binds and indirect draws of the set's jobs; adds the
    // draws to `stats`.
    void draw(frame_context& ctx, const instance_set& set, queue_stats& stats) const;
    // The counters of (pass, set) from the latest frame known done when this frame was culled
    // (frame_latency() + 1 before it); with `finished` (after backend::finish()), this frame's.
    gpu_cull_counts counts(std::uint8_t pass, const instance_set& set, bool finished = false) const;

private:
    struct set_copy {  // the device's copy of a set's arrays
        buffer_handle state;
        std::uint32_t capacity = 0;  // instances it holds room for
        std::uint64_t version = 0;
        std::uint64_t frame = ~0ull;  // the frame it was last made current in
        bool valid = false;
        std::uint32_t positions_at = 0, rotations_at = 0, scales_at = 0, tints_at = 0, variants_at = 0, animations_at = 0;
    };
    struct draw_job {  // one job a pass draws, with the record of its arguments
        group_job job;
        std::uint32_t group = 0;
    };
    struct target {  // one pass's culling of one set
        buffer_handle params, scratch, sorted, sorted_back, digits, totals, arguments, records, readback;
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
    };
    using key = std::pair<std::uint8_t, const instance_set*>;

    status ensure_shared();
    status make_current(frame_context& ctx, const instance_set& set, set_copy& copy);
    status make_target(frame_context& ctx, const instance_set& set, target& t);
    gpu_cull_counts read_counts(const target& t, std::uint64_t frame) const;
    status buffer(buffer_handle& h, const std::string& name, std::uint64_t bytes, buffer_usage usage = buffer_usage::static_);
    void release(buffer_handle& h);

    backend& backend_;
    pipeline_handle pipeline_, sort_pipeline_;
    buffer_handle stages_;  // the stage word of each dispatch, 256 bytes apart
    std::map<const instance_set*, set_copy> copies_;
    std::map<key, target> targets_;
    std::vector<buffer_handle> retired_;  // replaced while a stream still named them
    std::uint64_t frame_ = ~0ull;         // the frame culled last
    std::vector<std::uint32_t> scratch_;
};

}  // namespace pace
