// The render queue: collects the visible jobs of a pass, sorts them by (key, submission index),
// merges runs of equal (material, mesh, submesh) into instanced draws and encodes them, writing
// each instance's transform into the frame's instance buffer and dropping redundant binds.
#pragma once

#include <cstdint>
#include <vector>

#include "pace/camera.hpp"
#include "pace/render_pass.hpp"
#include "pace/submission_list.hpp"

namespace pace {

class render_queue {
public:
    // Per-instance data in the instance buffer: the model matrix.
    static constexpr std::size_t instance_stride = sizeof(glm::mat4);

    void begin(std::uint8_t pass, const camera& cam);
    // Culls the list's transforms against the camera and keys the jobs of the visible ones.
    void insert_visible(const submission_list& list, std::uint32_t list_index, profiler& prof);
    void sort(profiler& prof);
    std::uint32_t instance_count() const { return static_cast<std::uint32_t>(entries_.size()); }
    // Writes the sorted jobs' transforms into the frame's instance buffer (one update_buffer,
    // recorded outside any pass) and finds the batches.
    void encode_instances(frame_context& ctx);
    // Emits the batches' binds and instanced draws; call inside the pass.
    void encode_draws(frame_context& ctx);

    const queue_stats& stats() const { return stats_; }
    // The sorted order, as (list, job) pairs; valid after sort().
    struct job_ref {
        std::uint32_t list;
        std::uint32_t job;
    };
    std::vector<job_ref> sorted_jobs() const;

private:
    struct entry {
        std::uint64_t key;
        std::uint32_t seq;  // submission index: ties keep submission order
        std::uint32_t pad = 0;
    };

    std::uint8_t pass_ = 0;
    camera camera_;
    frustum frustum_;
    std::vector<entry> entries_;
    std::vector<job_ref> refs_;            // by seq
    struct batch {
        std::uint32_t begin, end;  // range of sorted entries
        job_ref first;
    };
    std::vector<batch> batches_;
    std::vector<std::uint32_t> visible_;   // scratch: visible transform indices
    std::vector<std::uint8_t> visible_mask_;  // scratch, for lists whose jobs are not grouped
    queue_stats stats_;
};

}  // namespace pace
