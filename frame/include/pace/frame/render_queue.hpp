/// \file
/// The render queue: collects what a pass draws, in the order of the 64-bit keys (sort_key.hpp),
/// and encodes it as instanced draws.
/// 
/// It sorts what differs. A crowd is many transforms with the same jobs (one per submesh), so the
/// queue culls transforms (cull_grid.hpp), sorts one 64-bit word per visible transform (its depth
/// over its submission index), and expands the jobs only when it forms batches: for each opaque
/// material in key order, the visible transforms of each job group that draws with it, in depth
/// order (one batch per group and submesh, a span of the one sorted list). That is the order a
/// sort of every job by (key, submission index) gives, without a sort entry per job (the key's
/// geometry field keeps each mesh's jobs of a material together: LOD levels batch apart). Translucent
/// jobs, whose order interleaves materials by depth, are sorted one entry per job. A precompiled
/// list keeps its stored order: it is culled, not keyed or sorted, and its jobs come first among
/// the jobs of their material (their stored keys have depth 0).
/// 
/// Instance sets (instance_set.hpp) go the same way: the cull stage tests each instance's sphere
/// (the model's, moved with it) and picks its LOD level from its projected size; its (level,
/// variant) is its job group, so each level is its own batch. Their records are built from the
/// set's arrays as they are written into the instance buffer.
/// 
/// Batches that draw the same instances in the same order (the submeshes of one mesh) share one
/// range of the frame's instance data. Culling, keying, sorting and the instance copy run in
/// parallel over fixed chunks, joined in order, so the result is the same for any thread count.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "pace/base/scratch_vector.hpp"
#include "pace/frame/camera.hpp"
#include "pace/frame/gpu_cull_counts.hpp"
#include "pace/frame/instance_set.hpp"
#include "pace/frame/job_groups.hpp"
#include "pace/frame/radix_sort.hpp"
#include "pace/frame/render_pass.hpp"
#include "pace/frame/submission_list.hpp"

namespace pace {

/// A set or list the queue leaves to GPU culling, with its index in the frame's sets or lists.
struct gpu_source {
    cull_source source{};  ///< the set or list
    std::uint32_t index = 0;  ///< its index among the frame's sets or lists
};

/// A pass's jobs for one frame: culled, keyed, sorted, batched into instanced draws and encoded.
class render_queue {
public:
    /// `contexts`: the material_context bits this queue draws; jobs of other materials are left out.
    /// `viewport_height`: the pixels the camera's vertical extent covers, for LOD selection (0:
    /// every instance set draws level 0).
    void begin(std::uint8_t pass, const camera& cam,
               std::uint8_t contexts = material_context::bit(material_context::world), float viewport_height = 0.0f);
    /// Culls against the columns [x0, x1] of the view (normalised device x, -1 to 1) from the next
    /// begin() on, not the whole frustum: a tile of the frame (sort-first rendering), the rest
    /// of what is drawn (levels, keys, the camera) unchanged.
    void set_cull_columns(float x0, float x1) { view_.cull_columns = {x0, x1}; }
    /// What a pass drawing the frame's jobs does in prepare(): begin, insert_visible for every
    /// list and instance set of the frame, sort. Returns instance_count().
    std::uint32_t prepare(frame_context& ctx, const camera& cam, std::uint8_t contexts, float viewport_height);
    /// Culls the list's transforms against the camera and keys the visible ones.
    void insert_visible(const submission_list& list, std::uint32_t list_index, profiler& prof);
    /// Culls the set's instances, picks each visible one's LOD level, and keys them.
    void insert_visible(const instance_set& set, std::uint32_t set_index, profiler& prof);
    /// Sorts, then forms the batches and finds which instance ranges they can share.
    void sort(profiler& prof, sort_algorithm algorithm = sort_algorithm::radix);
    /// Instances this queue writes into the frame's instance buffer (valid after sort()).
    std::uint32_t instance_count() const { return batching_.instances; }
    /// Writes the batches' instance records, in parallel, straight into the frame's mapped instance
    /// memory (ctx.instance_memory): the one copy of each. Without one, into the stream's data
    /// for one update_buffer, recorded outside any pass.
    /// First, outside the pass, records the GPU culling of the sets that go that way (ctx.gpu);
    /// with `occlusion`, their early phase (gpu_culling.hpp), the late one following the pass's
    /// draws in cull_late().
    struct occlusion_pass {
        render_target_handle target{};  ///< the pass's target, whose depth the pyramid is built from
        glm::uvec2 extent{0};         ///< its size, which the pass's viewport covers
    };
    /// Records the prepared draws of the frame's instances; with `occlusion`, culls its sets by the
    /// previous depth first.
    void encode_instances(frame_context& ctx, const occlusion_pass* occlusion = nullptr);
    /// Whether the pass can cull its GPU-culled sets by occlusion this frame: there are some, and it
    /// draws nothing translucent (which the late draws would have to come before).
    bool can_occlude(const frame_context& ctx) const { return ctx.gpu && !gpu_sources_.empty() && translucent_.empty(); }
    /// Outside the pass, after its early draws: the depth pyramid and the late culling of the sets.
    void cull_late(frame_context& ctx);
    /// Inside a second pass over the target: the late draws.
    void encode_late_draws(frame_context& ctx);
    /// Emits the batches' binds and instanced draws; call inside the pass. More than
    /// batches_per_range batches are split into ranges at batch boundaries, encoded in parallel
    /// into per-range streams and appended in order, each after a begin_range and binding
    /// everything it draws with.
    /// The GPU-culled sets' indirect draws come first.
    void encode_draws(frame_context& ctx);
    /// Batches the encoder records per draw range (a range a backend may record apart).
    static constexpr std::size_t batches_per_range = 64;

    /// What the latest frame drew.
    const queue_stats& stats() const { return stats_; }
    /// The drawn jobs in order, as (list, index into the list's jobs()), or for an instance set's
    /// (set_bit | set index, instance index); valid after sort().
    struct job_ref {
        std::uint32_t list{};  ///< the list's index, or the set's with set_bit
        std::uint32_t job{};  ///< the job's index in it
    };
    static constexpr std::uint32_t set_bit = 0x80000000u;  ///< Marks a job_ref's list as a set.
    /// The frame's jobs in their sorted order.
    std::vector<job_ref> sorted_jobs() const;

private:
    /// What a batch draws: one submesh with one material.
    struct identity {
        material_handle material{};
        mesh_handle mesh{};
        std::uint32_t submesh = 0;
        bool operator==(const identity&) const = default;
    };
    struct batch {
        identity what{};
        const std::uint32_t* visible = nullptr;  ///< its instances (visible indices), in order...
        std::size_t arena = 0;                   ///< ...or, while forming, where they are in batching_.arena
        const std::uint32_t* slots = nullptr;    ///< each instance's job within its group, or null:
        std::uint32_t slot = 0;                  ///< the same job for all
        std::uint32_t count = 0;
        std::uint32_t instance = 0;  ///< first instance, relative to this queue's range
        bool in_arena = false;
    };
    /// Per queue group: which jobs this queue draws.
    struct group_use {
        bool opaque = false, translucent = false;
    };

    /// Visible transforms in draw order, and each group's of them: the frame's own in depth order,
    /// and one per precompiled list in its transform order (the order its stored jobs keep).
    struct sequence {
        scratch_vector<std::uint32_t> order{};  ///< visible indices
        scratch_vector<std::uint32_t> by_group{};     ///< order partitioned by group (stable), unless one group
        std::vector<std::uint32_t> group_first{};  ///< by queue group: where its transforms start
        std::uint32_t single_group = std::uint32_t(-1);  ///< the group of every transform, if one_group
        bool one_group = true;
        /// `order` is grouped already: the frame's, sorted by (group, depth), with keys[k] the
        /// order word of order[k], whose low 56 bits (depth, then index) give its draw order; a
        /// set's in-order levels, written grouped, without keys (their order is the index's).
        bool sorted_by_group = false;
        const std::uint64_t* keys = nullptr;
        const std::uint32_t* grouped() const { return one_group || sorted_by_group ? order.data() : by_group.data(); }
        void note_group(std::uint32_t g, bool mixed);
        void partition(std::span<const std::uint32_t> vis_group, std::size_t groups);
    };
    /// The jobs of one bucket drawn from one sequence: (group, job within it), by group. A bucket
    /// is the key's fields above the depth: material << 15 | geometry (opaque), material << 15
    /// (translucent).
    struct use {
        std::uint32_t key{};
        std::uint32_t group{}, slot{};
        bool operator<(const use& o) const {
            return key != o.key ? key < o.key : group != o.group ? group < o.group : slot < o.slot;
        }
    };

    void cull_on_gpu(frame_context& ctx);
    void draw_on_gpu(frame_context& ctx);  ///< every GPU-culled source's draws, in key order
    void map_groups(const job_groups& from, std::vector<std::uint32_t>& map);
    /// Keys the visible transforms of the mask (n of them, in chunks), appending them to the
    /// frame's: source(t, v) is each one's entry in vis_source_ (v its visible index), group(t)
    /// its queue group, centre(t) its sphere's centre (for the depth), or with `kept` (a
    /// precompiled list) their order. (Instance sets key their own: insert_visible.)
    template <class Source, class Group, class Centre>
    std::uint32_t key_visible(std::size_t n, sequence* kept, Source source, Group group, Centre centre);
    void sort_translucent(sort_algorithm algorithm);
    std::vector<use> uses_of(const sequence& s, bool translucent) const;
    void add_bucket(const sequence& s, const use* first, const use* last);
    void add_by_key(std::span<const sequence* const> from, bool translucent);
    void build_batches();
    void add_elements(const identity& what, const std::uint32_t* visible, const std::uint32_t* slots, std::uint32_t slot,
                      std::uint32_t count);
    void add_element(const identity& what, std::uint32_t visible, std::uint32_t slot);
    identity identity_of(std::uint32_t group, std::uint32_t slot) const;
    /// Writes the record a visible transform's draw reads (a list's copied, a set's built from its
    /// arrays) to `to`; prefetch_record fetches what it reads.
    void write_record(std::uint64_t source, std::byte* to) const;
    void prefetch_record(std::uint64_t source) const;
    /// Writes the records of visible transforms [v, v_end), in that order, from `to`: a set's in
    /// the set's order built four at a time.
    void write_records_in_order(const std::uint32_t* v, const std::uint32_t* v_end, std::byte* to) const;

    void encode_range(frame_context& ctx, std::size_t first, std::size_t last, command_stream& s, queue_stats& st) const;

    /// What the pass sees from: its bits of the key, the contexts it draws, its camera and
    /// frustum (and the columns of a sort-first tile), and how projected sizes are measured.
    struct view_state {
        std::uint8_t pass = 0;
        std::uint8_t contexts = 0;
        pace::camera camera{};
        pace::frustum frustum{};
        glm::vec2 cull_columns{-1.0f, 1.0f};
        float lod_scale = 0.0f;  ///< projected diameter in pixels = radius * lod_scale (/ distance, perspective)
        bool perspective = true;
    } view_;
    std::vector<const submission_list*> lists_;  ///< by list index, as inserted
    std::vector<const instance_set*> sets_;      ///< by set index, as inserted
    std::vector<gpu_source> gpu_sources_;        ///< the sets and lists culled on the GPU (ctx.gpu)
    std::optional<occlusion_pass> occlusion_;    ///< this frame's, while the GPU sets cull by occlusion

    /// By list index: the list and version culled in the latest frame. A list seen unchanged
    /// gets its grid; one that changed since (resubmitted every frame) is culled flat, since
    /// building a grid costs more than the flat test it saves (bm_grid_build, bm_cull_key).
    struct seen_list {
        const submission_list* list = nullptr;
        std::uint64_t version = 0;
    };
    /// The job groups of every list and set, merged (equal job lists share one queue group).
    struct group_tables {
        job_groups groups{};
        std::vector<std::vector<std::uint32_t>> of_list{};  ///< by list: list group -> queue group
        std::vector<std::vector<std::uint32_t>> of_set{};   ///< by set: set group -> queue group
        std::vector<seen_list> seen{};
        std::vector<group_use> use{};                       ///< by queue group, this frame
    } tables_;

    /// The visible transforms of this frame, in submission order (lists, then sets): a list's
    /// as the address of its record (low bit 0), a set's as set index << 42 | level << 34 |
    /// instance index << 2 | 1 (its record is built from the set's arrays as it is copied).
    scratch_vector<std::uint64_t> vis_source_;
    /// By set index: the arrays a set's records are built from this frame.
    struct set_view {
        set_record_arrays arrays{};
        bool show_levels = false;  ///< tinted by level (instance_set::show_levels) instead
    };
    std::vector<set_view> set_views_;
    /// Their queue groups (the list and index follow from the pointer), where the frame's sort or
    /// a list's sequence reads them: those in a set's in-order sequence are left unwritten.
    scratch_vector<std::uint32_t> vis_group_;
    /// One word per visible transform of the lists that are not precompiled: its queue group's low
    /// 8 bits << 56 | depth24 << 32 | visible index. With at most 256 queue groups the sort takes
    /// the group too, which groups the transforms without a partition afterwards.
    scratch_vector<std::uint64_t> order_, order_scratch_;
    /// Per instance set with levels drawn in its own order (lod_level::depth_sorted false): their
    /// visible instances, grouped, in the set's order; no sort word. Drawn after the frame's of
    /// the same material. Those of this frame are the first loose_used_.
    std::vector<sequence> loose_;
    std::size_t loose_used_ = 0;
    sequence frame_;                       ///< from order_, sorted
    std::vector<sequence> precompiled_;    ///< one per precompiled list with visible transforms, in list order
    std::size_t precompiled_used_ = 0;     ///< of precompiled_ this frame (the rest keep their capacity)
    std::vector<std::uint32_t> rank_;      ///< visible index -> position in its sequence (merging groups)
    /// Translucent jobs of the frame: one sort entry each; seq indexes translucent_jobs_.
    struct stored_job {
        std::uint32_t visible{}, slot{};
    };
    std::vector<sort_entry> translucent_, translucent_scratch_;
    std::vector<stored_job> translucent_jobs_;

    /// The culling's working arrays, kept from frame to frame.
    struct cull_scratch {
        scratch_vector<std::uint8_t> mask{};            ///< per transform of the list being culled
        scratch_vector<float> depth{};                 ///< per instance of the set being culled: its distance over the far plane
        scratch_vector<std::uint16_t> combination{};    ///< and its level * variants + variant (level_pick.hpp)
        std::vector<std::uint32_t> chunk_visible{};  ///< per culling chunk: visible transforms (a prefix sum after)
        std::vector<std::uint32_t> chunk_sorted{};   ///< per culling chunk of a set: those sorted by depth
        std::vector<std::uint32_t> chunk_groups{};   ///< per (chunk, in-order group) of a set: its count, then its place
    } scratch_;
    /// The frame's batches and what they draw, kept from frame to frame.
    struct batch_state {
        std::vector<batch> batches{};
        std::vector<std::uint32_t> arena{}, arena_slots{};  ///< instances of batches formed element by element
        std::vector<std::uint32_t> written{};               ///< indices of batches that write their range
        std::uint32_t instances = 0;
        std::vector<command_stream> range_streams{};        ///< one per draw range, reused
    } batching_;
    queue_stats stats_;
};

}  // namespace pace
