/// \file
/// Render passes: the renderer's configuration, run in the order added. A pass first prepares
/// (culls and sorts its jobs), then encodes its commands; passes can be disabled or replaced
/// at run time.
#pragma once

#include <array>
#include <functional>

#include <cstdint>
#include <span>
#include <string>

#include "pace/stream/command_stream.hpp"
#include "pace/frame/lod.hpp"
#include "pace/base/profiler.hpp"
#include "pace/device/render_target.hpp"
#include "pace/base/resource_handles.hpp"

namespace pace {

class scene_database;
class submission_list;
class instance_set;
class gpu_culling;

/// Where instance sets are culled: on the CPU (the render queue), or on the GPU (gpu_culling.hpp).
enum class culling_mode : std::uint8_t { cpu, gpu };

/// How the queue sorts: the baselines std::sort and tbb::parallel_sort, or the parallel radix sort.
enum class sort_algorithm : std::uint8_t { std_sort, tbb_sort, radix };

/// What a pass sees of its frame: the backend, the stream, the frame's sets and lists, the profiler.
struct frame_context {
    const scene_database& scene;  ///< the meshes and materials jobs name
    std::span<const submission_list* const> lists{};  ///< the frame's submission lists
    std::span<const instance_set* const> sets{};  ///< the frame's instance sets
    command_stream& stream;  ///< where the pass records its commands
    profiler& prof;  ///< where the pass times its stages
    std::uint8_t pass_index = 0;         ///< the pass's bits of the sort key
    buffer_handle instance_buffer{};       ///< this frame's per-instance data
    std::uint32_t first_instance = 0;    ///< where this pass's instances start in it
    /// The frame's region of the instance buffer, mapped (buffer_usage::mapped): passes write
    /// their instances there in place, at first_instance, and bind the buffer at instance_base
    /// (where the region starts). Empty: they record update_buffer commands instead.
    std::span<std::byte> instance_memory{};
    std::uint64_t instance_base = 0;  ///< bytes into instance_buffer where the frame's region starts
    std::uint32_t target_width = 0;      ///< size of the default target
    std::uint32_t target_height = 0;  ///< size of the default target
    std::uint64_t frame_index = 0;  ///< frames rendered before this one
    float time = 0.0f;                   ///< the renderer's clock, seconds (renderer::set_time)
    sort_algorithm sort = sort_algorithm::radix;  ///< how the pass sorts its keys
    /// Set: instance sets and submission lists are culled and drawn on the GPU (where
    /// gpu_culling::refusal allows).
    gpu_culling* gpu = nullptr;
    /// With gpu: passes that can (default_pass) cull those sets by occlusion too.
    bool occlusion = false;
    /// Called after each range of draws is encoded, with the jobs it drew, at a point where the
    /// stream may be cut and its commands so far handed to the backend (intermediary submission).
    /// Returns the milliseconds it spent, which the encoder leaves out of its own time.
    std::function<double(std::uint32_t jobs)> range_encoded{};
};

/// What a pass drew in the latest frame.
struct queue_stats {
    std::uint32_t visible_transforms = 0;  ///< transforms that passed culling
    std::uint32_t culled_instances = 0;    ///< transforms outside the frustum
    std::uint32_t occluded_instances = 0;  ///< in the frustum, hidden (occlusion culling), not drawn
    /// Instance sets culled on the GPU: their counts above are those of frame `gpu_counts_frame`
    /// (read a few frames late, gpu_culling.hpp); gpu_sets counts the sets.
    std::uint32_t gpu_sets = 0;
    std::uint64_t gpu_counts_frame = 0;  ///< the frame the GPU-culled counts are of
    std::uint32_t gpu_visible = 0;  ///< the part of visible_transforms that is theirs
    std::uint32_t jobs = 0;                ///< visible jobs = instances drawn
    std::uint32_t batches = 0;             ///< instanced draws (per material pass)
    std::uint32_t binds_skipped = 0;       ///< redundant binds the encoder dropped
    std::uint32_t instances_written = 0;   ///< transforms written to the instance buffer
    std::uint32_t sort_entries = 0;        ///< words sorted: one per visible transform, one per translucent job
    /// Hierarchical culling (cull_grid.hpp): grid cells wholly outside, wholly inside and
    /// straddling the frustum, and the spheres tested one by one (all of a list without a grid). @{
    std::uint32_t cells_outside = 0, cells_inside = 0, cells_straddling = 0;
    /// @}
    std::uint32_t spheres_tested = 0;  ///< spheres tested one by one
    std::uint64_t triangles = 0;  ///< drawn: index count / 3 of every draw, times its instances
    /// Visible instances per LOD level (instance sets; a list's transforms count at level 0).
    std::array<std::uint32_t, max_lod_levels> lod_instances{};
};

/// The interface of a pass: prepare (cull and sort, side by side with other passes) and encode.
class render_pass {
public:
    /// A pass named `name` (what configurations and reports call it).
    explicit render_pass(std::string name) : name_(std::move(name)) {}
    virtual ~render_pass() = default;

    /// What configurations and reports call it.
    const std::string& name() const { return name_; }
    bool enabled = true;  ///< a disabled pass encodes encode_disabled() instead
    /// The size of the target the pass draws into, where that is not the frame's size (an
    /// off-screen target of another size); zero: the frame's size.
    glm::uvec2 target_size{0};
    /// Or, above 0, the target is this fraction of the frame (render_target_desc::scale) and
    /// follows it when the renderer is resized.
    float target_scale = 0.0f;

    /// Cull, key and sort. Returns the number of instances the pass will write this frame.
    /// Passes prepare side by side (thesis 3.3.6), so prepare reads the frame's lists and scene
    /// and changes nothing but the pass's own state; it records nothing into the stream.
    virtual std::uint32_t prepare(frame_context& ctx) = 0;
    /// Records the pass's commands into the frame's stream, after every pass has prepared.
    virtual void encode(frame_context& ctx) = 0;
    /// Encoded instead of encode() while the pass is disabled: what a pass whose target later
    /// passes read leaves there when off (the shadow map: cleared, so nothing is in shadow).
    virtual void encode_disabled(frame_context&) {}
    /// The instances encode_disabled writes (reserved for it as prepare's are).
    virtual std::uint32_t instances_when_disabled() const { return 0; }
    /// What it drew in the latest frame.
    virtual queue_stats stats() const { return {}; }

protected:
    /// The pixels the pass covers: target_size, or the frame's.
    glm::uvec2 extent(const frame_context& ctx) const {
        if (target_scale > 0.0f) return {scaled_side(ctx.target_width, target_scale), scaled_side(ctx.target_height, target_scale)};
        return {target_size.x ? target_size.x : ctx.target_width, target_size.y ? target_size.y : ctx.target_height};
    }

private:
    std::string name_;
};

}  // namespace pace
