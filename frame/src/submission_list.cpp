#include "pace/frame/submission_list.hpp"

#include <algorithm>

#include "pace/base/log.hpp"
#include "pace/frame/sort_key.hpp"

namespace pace {

bool submission_list::submit(const scene_database& scene, const renderable& r) {
    if (precompiled_) {
        log(log_level::error, log_code::invalid_argument, "submission_list: precompiled lists are frozen; clear() first");
        return false;
    }
    return r.emit(scene, *this);
}

std::uint32_t submission_list::add_transform(const instance_record& record, const bounding_sphere& world) {
    records_.push_back(record);
    sx_.push_back(world.center.x);
    sy_.push_back(world.center.y);
    sz_.push_back(world.center.z);
    sr_.push_back(world.radius);
    job_begin_.push_back(static_cast<std::uint32_t>(jobs_.size()));
    job_count_.push_back(0);
    group_of_.push_back(job_groups::empty);
    grid_ready_.store(false, std::memory_order_relaxed);
    ++version_;
    return static_cast<std::uint32_t>(records_.size() - 1);
}

void submission_list::add_job(const render_job& job) {
    // Jobs stay grouped while each one belongs to the latest transform.
    if (job.transform + 1 != records_.size()) grouped_ = false;
    if (job.transform < job_count_.size()) ++job_count_[job.transform];
    ++version_;
    if (grouped_) {
        group_of_[job.transform] = groups_.with(group_of_[job.transform], group_job::of(job));
    } else {
        groups_ready_.store(false, std::memory_order_relaxed);
    }
    jobs_.push_back(job);
}

void submission_list::ensure_groups() const {
    if (groups_ready_.load(std::memory_order_acquire)) return;
    std::lock_guard lock(derive_mutex_);
    if (groups_ready_.load(std::memory_order_relaxed)) return;
    // Jobs by transform, keeping their order: a counting sort over job_begin_'s sizes.
    const std::size_t n = records_.size();
    std::vector<std::uint32_t> at(n + 1, 0);
    for (std::size_t t = 0; t < n; ++t) at[t + 1] = at[t] + job_count_[t];
    by_transform_.assign(jobs_.size(), 0);
    std::vector<std::uint32_t> next(at.begin(), at.end() - 1);
    for (std::uint32_t k = 0; k < jobs_.size(); ++k) {
        const std::uint32_t t = jobs_[k].transform;
        if (t >= n) continue;  // a job of no transform is never drawn
        by_transform_[next[t]++] = k;
    }
    groups_.clear();
    group_of_.assign(n, job_groups::empty);
    for (std::size_t t = 0; t < n; ++t)
        for (std::uint32_t i = at[t]; i < at[t + 1]; ++i)
            group_of_[t] = groups_.with(group_of_[t], group_job::of(jobs_[by_transform_[i]]));
    by_transform_first_ = std::move(at);
    groups_ready_.store(true, std::memory_order_release);
}

const job_groups& submission_list::groups() const {
    ensure_groups();
    return groups_;
}

std::span<const std::uint32_t> submission_list::transform_groups() const {
    ensure_groups();
    return group_of_;
}

std::uint32_t submission_list::job_index(std::uint32_t transform, std::uint32_t j) const {
    if (grouped_) return job_begin_[transform] + j;
    ensure_groups();
    return by_transform_[by_transform_first_[transform] + j];
}

const cull_grid* submission_list::grid() const {
    if (records_.size() < cull_grid::min_spheres) return nullptr;
    if (!grid_ready_.load(std::memory_order_acquire)) {
        std::lock_guard lock(derive_mutex_);
        if (!grid_ready_.load(std::memory_order_relaxed)) {
            grid_.build({sx_.data(), sy_.data(), sz_.data(), sr_.data(), sx_.size()});
            grid_ready_.store(true, std::memory_order_release);
        }
    }
    return &grid_;
}

bool submission_list::emit(const scene_database&, job_sink& out) const {
    if (grouped_) {
        for (std::size_t t = 0; t < records_.size(); ++t) {
            const std::uint32_t nt = out.add_transform(records_[t], {{sx_[t], sy_[t], sz_[t]}, sr_[t]});
            for (std::uint32_t j = job_begin_[t]; j < job_begin_[t] + job_count_[t]; ++j) {
                render_job job = jobs_[j];
                job.transform = nt;
                out.add_job(job);
            }
        }
        return true;
    }
    std::vector<std::uint32_t> remap(records_.size());
    for (std::size_t t = 0; t < records_.size(); ++t)
        remap[t] = out.add_transform(records_[t], {{sx_[t], sy_[t], sz_[t]}, sr_[t]});
    for (render_job job : jobs_) {
        job.transform = remap[job.transform];
        out.add_job(job);
    }
    return true;
}

void submission_list::precompile(std::uint8_t pass) {
    for (render_job& j : jobs_) j.key = sort_key::encode(pass, j.translucent, j.material_key, 0, sort_key::geometry_of(j.mesh.index, j.submesh));
    std::stable_sort(jobs_.begin(), jobs_.end(), [](const render_job& a, const render_job& b) { return a.key < b.key; });
    precompiled_ = true;
    grouped_ = false;
    ++version_;
    groups_ready_.store(false, std::memory_order_relaxed);
    ensure_groups();
}

void submission_list::clear() {
    jobs_.clear();
    records_.clear();
    sx_.clear(), sy_.clear(), sz_.clear(), sr_.clear();
    job_begin_.clear(), job_count_.clear();
    precompiled_ = false;
    grouped_ = true;
    groups_.clear();
    group_of_.clear(), by_transform_.clear(), by_transform_first_.clear();
    groups_ready_.store(true, std::memory_order_relaxed);
    grid_.clear();
    grid_ready_.store(false, std::memory_order_relaxed);
    ++version_;
}

void submission_list::reserve(std::size_t transforms, std::size_t jobs) {
    jobs_.reserve(jobs);
    records_.reserve(transforms);
    for (auto* v : {&sx_, &sy_, &sz_, &sr_}) v->reserve(transforms);
    job_begin_.reserve(transforms);
    job_count_.reserve(transforms);
    group_of_.reserve(transforms);
}

}  // namespace pace
