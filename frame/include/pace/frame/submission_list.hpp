/// \file
/// The submission list: renderables turned into cached render jobs, plus the transforms and
/// world bounding spheres they refer to (stored structure-of-arrays for culling).
/// It is a renderable itself, so lists nest; a precompiled list stores its jobs pre-keyed and
/// pre-sorted, ready for the queue, and is frozen until cleared.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <span>
#include <vector>

#include "pace/frame/cull_grid.hpp"
#include "pace/frame/job_groups.hpp"
#include "pace/frame/renderable.hpp"

namespace pace {

/// Transforms as structure of arrays with their jobs interned, resubmitted or precompiled.
class submission_list final : public renderable, public job_sink {
public:
    /// Emits `r` into this list. False when nothing was added: a precompiled list refuses new
    /// work, and an instance of a removed mesh or material emits nothing.
    bool submit(const scene_database& scene, const renderable& r);

    /// Computes every job's key (depth bits zero: the static order) and sorts the jobs stably
    /// by it. Culling still applies per transform; the sorted order is what the queue starts from.
    void precompile(std::uint8_t pass = 0);
    /// Whether the list keeps its keys from frame to frame.
    bool precompiled() const { return precompiled_; }

    /// Removes every transform and job.
    void clear();
    /// Makes room for `transforms` and `jobs`.
    void reserve(std::size_t transforms, std::size_t jobs);

    /// job_sink
    std::uint32_t add_transform(const instance_record& record, const bounding_sphere& world) override;
    /// Adds a job drawing one of the transforms added.
    void add_job(const render_job& job) override;

    /// renderable: appends this list's transforms and jobs to `out` (nesting).
    bool emit(const scene_database& scene, job_sink& out) const override;

    /// The jobs, in submission order.
    std::span<const render_job> jobs() const { return jobs_; }
    /// Per transform: the record the GPU reads (instance_record.hpp), written as it is.
    std::span<const instance_record> records() const { return records_; }
    /// Transforms added.
    std::size_t transform_count() const { return records_.size(); }

    /// Culling data, one entry per transform.
    std::span<const float> sphere_x() const { return sx_; }
    /// The spheres' centres' y, one per transform.
    std::span<const float> sphere_y() const { return sy_; }
    /// The spheres' centres' z, one per transform.
    std::span<const float> sphere_z() const { return sz_; }
    /// The spheres' radii, one per transform.
    std::span<const float> sphere_r() const { return sr_; }
    /// True while each transform's jobs are contiguous and in transform order; then the jobs of
    /// transform t are jobs()[job_begin[t] .. job_begin[t] + job_count[t]). Precompiled lists
    /// are not grouped: the queue scans their jobs in pre-sorted order instead.
    bool grouped() const { return grouped_; }
    /// Per transform, its first job.
    std::span<const std::uint32_t> job_begin() const { return job_begin_; }
    /// Per transform, its jobs.
    std::span<const std::uint32_t> job_count() const { return job_count_; }

    /// The job groups (job_groups.hpp) of the transforms: transform t's jobs are groups().jobs(
    /// transform_groups()[t]), the j-th of them being jobs()[job_index(t, j)]. Kept as jobs are
    /// added to a grouped list; worked out on first use after a list stops being grouped.
    const job_groups& groups() const;
    /// Per transform, its job group (the distinct job lists, job_groups).
    std::span<const std::uint32_t> transform_groups() const;
    /// The index of transform `transform`'s `j`th job in jobs().
    std::uint32_t job_index(std::uint32_t transform, std::uint32_t j) const;
    /// The culling grid over the spheres, built on first use after the transforms change; null
    /// for lists too small for one (cull_grid::min_spheres).
    const cull_grid* grid() const;
    /// Counts every change (a transform or job added, a clear, a precompile): a queue that saw
    /// the same version in an earlier frame knows the list stayed, and that its grid pays.
    std::uint64_t version() const { return version_; }

private:
    void ensure_groups() const;
    std::vector<render_job> jobs_;
    std::vector<instance_record> records_;
    std::vector<float> sx_, sy_, sz_, sr_;
    std::vector<std::uint32_t> job_begin_, job_count_;
    bool precompiled_ = false;
    bool grouped_ = true;
    std::uint64_t version_ = 0;

    /// Derived data, worked out on first use by whichever pass asks first (passes prepare in
    /// parallel): the groups of an ungrouped list, and the culling grid.
    mutable std::mutex derive_mutex_;
    mutable std::atomic<bool> groups_ready_{true};
    mutable std::atomic<bool> grid_ready_{false};
    mutable job_groups groups_;
    mutable std::vector<std::uint32_t> group_of_;     ///< per transform
    mutable std::vector<std::uint32_t> by_transform_; ///< ungrouped: job indices, transform by transform
    mutable std::vector<std::uint32_t> by_transform_first_;  ///< where each transform's start in it
    mutable cull_grid grid_;
};

}  // namespace pace
