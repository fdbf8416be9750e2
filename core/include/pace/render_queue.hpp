// The render queue: collects the visible jobs of a pass, sorts them by (key, submission index),
// culling and keying in parallel over fixed chunks of transforms (per-chunk buckets, no lock or
// atomic per instance, chunk results joined in order, so the result is the same for any number
// of threads),
// merges runs of equal (material, mesh, submesh) into instanced draws and encodes them, writing
// each instance's transform into the frame's instance buffer and dropping redundant binds.
// A batch whose instances are the same transforms in the same order as the last written batch
// (the submeshes of one mesh, sorted alike) reuses that range instead of writing it again.
#pragma once

#include <cstdint>
#include <vector>

#include "pace/camera.hpp"
#include "pace/radix_sort.hpp"
#include "pace/render_pass.hpp"
#include "pace/submission_list.hpp"

namespace pace {

class render_queue {
public:
    // Per-instance data in the instance buffer: the model matrix.
    static constexpr std::size_t instance_stride = sizeof(glm::mat4);

    // `contexts`: the material_context bits this queue draws; jobs of other materials are left out.
    void begin(std::uint8_t pass, const camera& cam,
               std::uint8_t contexts = material_context::bit(material_context::world));
    // What a pass drawing the frame's jobs does in prepare(): begin, insert_visible for every
    // list of the frame, sort. Returns instance_count().
    std::uint32_t prepare(frame_context& ctx, const camera& cam, std::uint8_t contexts);
    // Culls the list's transforms against the camera and keys the jobs of the visible ones.
    void insert_visible(const submission_list& list, std::uint32_t list_index, profiler& prof);
    // Sorts, then finds the batches and which instance ranges they can share.
    void sort(profiler& prof, sort_algorithm algorithm = sort_algorithm::radix);
    // Instances this queue writes into the frame's instance buffer (valid after sort()).
    std::uint32_t instance_count() const { return instances_; }
    // Writes the sorted jobs' transforms into the frame's instance buffer (one update_buffer,
    // recorded outside any pass) and finds the batches.
    void encode_instances(frame_context& ctx);
    // Emits the batches' binds and instanced draws; call inside the pass. More than
    // batches_per_range batches are split into ranges at batch boundaries, encoded in parallel
    // into per-range streams and appended in order, each after a begin_range and binding
    // everything it draws with.
    void encode_draws(frame_context& ctx);
    static constexpr std::size_t batches_per_range = 64;

    const queue_stats& stats() const { return stats_; }
    // The sorted order, as (list, job) pairs; valid after sort().
    struct job_ref {
        std::uint32_t list;
        std::uint32_t job;
    };
    std::vector<job_ref> sorted_jobs() const;

private:
    using entry = sort_entry;  // seq: submission index; ties keep submission order

    std::uint8_t pass_ = 0;
    std::uint8_t contexts_ = 0;
    camera camera_;
    frustum frustum_;
    std::vector<entry> entries_;
    // What the batcher and encoder need of a job, captured while keying (when the job is in
    // cache) so that nothing after the sort chases jobs through the submission lists.
    struct job_info {
        std::uint32_t list, job, transform;
        std::uint32_t material, mesh, submesh;  // batch identity (handle indices)
    };
    std::vector<job_info> infos_;          // by seq
    std::vector<job_info> sorted_;         // in sorted order
    struct batch {
        std::uint32_t begin, end;   // range of sorted entries
        std::uint32_t instance;     // first instance, relative to this queue's range
        bool reused;                // shares the range of an earlier batch
    };
    void build_batches();
    void encode_range(frame_context& ctx, std::size_t first, std::size_t last, command_stream& s, queue_stats& st) const;

    std::vector<const submission_list*> lists_;  // by list index, as inserted
    std::uint32_t instances_ = 0;
    std::vector<batch> batches_;
    // Per-chunk buckets, reused frame after frame.
    struct chunk {
        std::vector<std::uint32_t> visible;  // transform indices
        std::vector<entry> entries;          // seq relative to the chunk
        std::vector<job_info> infos;
    };
    std::vector<chunk> chunks_;
    std::vector<command_stream> range_streams_;  // one per draw range, reused
    std::vector<entry> scratch_;              // radix sort ping-pong buffer
    std::vector<std::uint8_t> visible_mask_;  // for lists whose jobs are not grouped
    queue_stats stats_;
};

}  // namespace pace
