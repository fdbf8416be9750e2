/// \file
/// The renderer: where the application submits renderables and asks for frames. It owns the
/// pass list, the frame's instance buffer and command stream, and hands the stream to the backend.
#pragma once

#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include <tbb/task_arena.h>

#include "pace/device/backend.hpp"
#include "pace/frame/gpu_cull_counts.hpp"
#include "pace/frame/instance_set.hpp"
#include "pace/base/profiler.hpp"
#include "pace/frame/render_pass.hpp"
#include "pace/frame/scene_database.hpp"
#include "pace/frame/submission_list.hpp"

namespace pace {

class gpu_culling;             ///< frame/src/gpu_culling.hpp
class device_instance_memory;  ///< frame/src/device_instance_memory.hpp

struct frame_stats {
    /// Transforms that passed culling and that were culled, summed over passes. Instance sets
    /// culled on the GPU count from the counters of frame gpu_counts_frame, a few frames back.
    std::uint32_t visible_instances = 0;
    std::uint32_t culled_instances = 0;  ///< transforms outside the frustum, every pass
    std::uint32_t occluded_instances = 0;  ///< in the frustum but hidden (occlusion culling), not drawn
    std::uint32_t gpu_sets = 0;  ///< (pass, set or list) pairs culled on the GPU
    std::uint32_t gpu_visible_instances = 0;  ///< the part of visible_instances that is theirs
    std::uint64_t gpu_counts_frame = 0;  ///< the frame GPU-culled counts are of (a few frames late)
    std::uint32_t jobs = 0;               ///< jobs drawn (one per instance and submesh)
    std::uint32_t draws = 0;  ///< instanced draws, every pass
    std::uint32_t state_changes = 0;  ///< pipelines and parameter blocks bound
    std::uint32_t binds_skipped = 0;  ///< redundant binds the encoder dropped
    std::uint32_t parts = 0;  ///< pieces the frame went to the backend in (1 without intermediary submission)
    std::uint64_t triangles = 0;  ///< drawn, summed over passes
    std::array<std::uint32_t, max_lod_levels> lod_instances{};  ///< visible instances per LOD level, summed over passes
};

/// Where the application submits renderables and asks for frames, pass by pass.
class renderer {
public:
    /// Draws frames of the backend's default target size.
    renderer(backend& b, scene_database& scene);
    /// The same, saying the size: render() refuses to draw when it is not the backend's.
    renderer(backend& b, scene_database& scene, std::uint32_t width, std::uint32_t height);
    ~renderer();
    renderer(const renderer&) = delete;
    renderer& operator=(const renderer&) = delete;

    /// Into the renderer's own submission list (false if r could not be added).
    bool submit(const renderable& r);
    /// References an application-owned list (e.g. precompiled); it must outlive its frames.
    void submit(const submission_list& list);
    /// References an application-owned instance set (a crowd), drawn every frame from its arrays
    /// as they stand; it must outlive its frames.
    void submit(const instance_set& set);
    /// Moves the set's state into memory the backend's device reads in place (a mapped storage
    /// buffer, a region per frame in flight: device_instance_memory.hpp), where GPU culling reads
    /// it with no copy; each frame's spans are then that frame's region (take them again each
    /// frame), and rewrite_positions() and the like write it without a copy. CPU culling reads
    /// it there too. The set may be submitted or not; the renderer moves it back into its own
    /// memory when it goes. The backend's error if the buffer cannot be made.
    status place_on_device(instance_set& set);
    /// Empties the renderer's own list and forgets the referenced lists and sets.
    void clear_submission_list();

    /// Adds a pass after the others; the renderer owns it.
    render_pass& add_pass(std::unique_ptr<render_pass> pass);
    /// Replaces pass `index`; an error when there is none.
    status replace_pass(std::size_t index, std::unique_ptr<render_pass> pass);
    /// Hands every pass back, in order (a configuration being replaced); none is left.
    std::vector<std::unique_ptr<render_pass>> take_passes() { return std::exchange(passes_, {}); }
    /// Passes.
    std::size_t pass_count() const { return passes_.size(); }
    /// Pass `index`, or null.
    render_pass* pass(std::size_t index) { return index < passes_.size() ? passes_[index].get() : nullptr; }

    /// Worker threads for culling, sorting and encoding (a TBB arena); 0 = all cores.
    void set_threads(std::uint32_t threads);
    /// Worker threads its task arena runs.
    std::uint32_t threads() const { return static_cast<std::uint32_t>(arena_->max_concurrency()); }
    /// Runs `work` on the renderer's workers (the application's own parallel updates, with
    /// pace::parallel_for inside, then use the same threads the frame does).
    void run_on_workers(const std::function<void()>& work) { arena_->execute(work); }
    /// How passes sort their keys.
    void set_sort(sort_algorithm s) { sort_ = s; }
    /// Where instance sets and submission lists are culled (gpu_culling.hpp); cpu by default.
    void set_culling(culling_mode mode) { culling_ = mode; }
    /// Where instance sets and lists are culled: on the CPU or the GPU.
    culling_mode culling() const { return culling_; }
    /// Occlusion culling of the GPU-culled sets (gpu_culling.hpp), off by default: each default_pass
    /// whose viewport covers its target (depth32f, one sample) and that draws nothing translucent
    /// draws in two passes around a depth pyramid. Takes effect with culling_mode::gpu.
    void set_occlusion(bool on) { occlusion_ = on; }
    /// Whether GPU-culled sets are culled by occlusion too.
    bool occlusion() const { return occlusion_; }
    /// Waits for the device, then the GPU culling counters of the latest frame, summed over its
    /// passes and sets (valid: some were culled on the GPU).
    result<gpu_cull_counts> latest_gpu_counts();
    /// Intermediary submission (thesis 3.3.4): once `jobs` jobs have been encoded since the last
    /// hand-off, the commands so far go to the backend (execute_part) at the next range boundary,
    /// so it starts on them while the rest of the frame is encoded. 0 (the default): the frame
    /// goes over whole. The stream and the image are the same either way.
    void set_intermediary_submission(std::uint32_t jobs) { hand_off_.jobs = jobs; }
    /// Jobs per intermediary submission (0: the frame is submitted whole).
    std::uint32_t intermediary_submission() const { return hand_off_.jobs; }

    /// Resizes the backend's default target (and its window, and the targets made with a scale);
    /// the next frame culls, picks LOD levels and sets viewports for the new size.
    status resize(std::uint32_t width, std::uint32_t height);
    /// The default target's size.
    extent2d size() const { return {width_, height_}; }

    /// Prepares every enabled pass, encodes them into one stream and executes it.
    status render();

    /// The stream of the latest frame.
    const command_stream& last_stream() const { return stream_; }
    /// The instance data the latest frame wrote (its region of the mapped instance buffer), for
    /// checks and hashes: the stream carries where it is, not the bytes. Valid until the next frame.
    std::span<const std::byte> last_instance_data() const { return instances_.last; }
    /// FNV-1a of the latest frame: its stream and its instance data.
    std::uint64_t frame_hash() const;
    /// What the latest frame drew and how long its stages took.
    const frame_stats& stats() const { return stats_; }
    /// Where the frame's stages are timed.
    pace::profiler& profiler() { return profiler_; }
    /// Frames rendered.
    std::uint64_t frame_index() const { return frame_index_; }
    /// The clock skinned programs play animations by (the pass block's time), seconds. The
    /// application sets it (a fixed step keeps frames reproducible); it starts at 0.
    void set_time(double seconds) { time_ = seconds; }
    /// The clock animations play by, seconds.
    double time() const { return time_; }

private:
    status ensure_instance_capacity(std::uint32_t instances);
    /// Hands stream_[hand_off_.handed, end) to the backend: a part, or the frame's last piece.
    status hand_over(bool last);

    backend& backend_;
    scene_database& scene_;
    std::uint32_t width_, height_;
    status size_error_;  ///< the size given differs from the backend's
    submission_list own_list_;
    std::vector<const submission_list*> lists_;
    std::vector<const instance_set*> sets_;
    std::vector<std::unique_ptr<render_pass>> passes_;
    /// The instances live in one mapped buffer of frame_latency() + 1 regions (instances_);
    /// frame F writes region F % regions, which no frame the device may still read uses. At
    /// least six: what the threaded pipeline needs at its default depth, so that a frame's
    /// stream (which names the region) is the same serial or threaded.
    static constexpr std::uint32_t min_instance_regions = 6;
    culling_mode culling_ = culling_mode::cpu;
    bool occlusion_ = false;
    std::unique_ptr<gpu_culling> gpu_;  ///< made on the first frame culled on the GPU
    std::unique_ptr<device_instance_memory> device_memory_;  ///< made by the first place_on_device
    /// The frames' instance records: one mapped buffer of `regions` regions of `capacity`
    /// records, and where the latest frame wrote its own.
    struct instance_ring {
        buffer_handle buffer{};
        std::span<std::byte> memory{};
        std::uint32_t capacity = 0;
        std::uint32_t regions = 1;
        std::span<const std::byte> last{};
    } instances_;
    command_stream stream_;
    frame_stats stats_;
    pace::profiler profiler_;
    std::vector<pace::profiler> pass_profilers_;  ///< one per pass while passes prepare side by side
    std::uint64_t frame_index_ = 0;
    double time_ = 0.0;
    std::unique_ptr<tbb::task_arena> arena_ = std::make_unique<tbb::task_arena>();
    sort_algorithm sort_ = sort_algorithm::radix;
    /// Intermediary submission: pieces of the frame's stream handed to the backend as it is
    /// encoded, every `jobs` jobs (0: the frame whole).
    struct hand_off_state {
        std::uint32_t jobs = 0;
        std::uint32_t jobs_since = 0;  ///< jobs encoded since the last piece
        std::size_t handed = 0;        ///< command bytes of stream_ already handed to the backend
        command_stream part{};         ///< the piece being handed over
        status error{};                ///< the first error of this frame's parts
    } hand_off_;
};

}  // namespace pace
