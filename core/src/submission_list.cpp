#include "pace/submission_list.hpp"

#include <algorithm>

#include "pace/log.hpp"
#include "pace/sort_key.hpp"

namespace pace {

bool submission_list::submit(const scene_database& scene, const renderable& r) {
    if (precompiled_) {
        log(log_level::error, log_code::invalid_argument, "submission_list: precompiled lists are frozen; clear() first");
        return false;
    }
    r.emit(scene, *this);
    return true;
}

std::uint32_t submission_list::add_transform(const glm::mat4& transform, const bounding_sphere& world) {
    transforms_.push_back(transform);
    sx_.push_back(world.center.x);
    sy_.push_back(world.center.y);
    sz_.push_back(world.center.z);
    sr_.push_back(world.radius);
    job_begin_.push_back(static_cast<std::uint32_t>(jobs_.size()));
    job_count_.push_back(0);
    return static_cast<std::uint32_t>(transforms_.size() - 1);
}

void submission_list::add_job(const render_job& job) {
    // Jobs stay grouped while each one belongs to the latest transform.
    if (job.transform + 1 != transforms_.size()) grouped_ = false;
    if (job.transform < job_count_.size()) ++job_count_[job.transform];
    jobs_.push_back(job);
}

void submission_list::emit(const scene_database&, job_sink& out) const {
    if (grouped_) {
        for (std::size_t t = 0; t < transforms_.size(); ++t) {
            const std::uint32_t nt = out.add_transform(transforms_[t], {{sx_[t], sy_[t], sz_[t]}, sr_[t]});
            for (std::uint32_t j = job_begin_[t]; j < job_begin_[t] + job_count_[t]; ++j) {
                render_job job = jobs_[j];
                job.transform = nt;
                out.add_job(job);
            }
        }
        return;
    }
    std::vector<std::uint32_t> remap(transforms_.size());
    for (std::size_t t = 0; t < transforms_.size(); ++t)
        remap[t] = out.add_transform(transforms_[t], {{sx_[t], sy_[t], sz_[t]}, sr_[t]});
    for (render_job job : jobs_) {
        job.transform = remap[job.transform];
        out.add_job(job);
    }
}

void submission_list::precompile(std::uint8_t pass) {
    for (render_job& j : jobs_) j.key = sort_key::encode(pass, j.translucent, j.material_key, 0);
    std::stable_sort(jobs_.begin(), jobs_.end(), [](const render_job& a, const render_job& b) { return a.key < b.key; });
    precompiled_ = true;
    grouped_ = false;
}

void submission_list::clear() {
    jobs_.clear();
    transforms_.clear();
    sx_.clear(), sy_.clear(), sz_.clear(), sr_.clear();
    job_begin_.clear(), job_count_.clear();
    precompiled_ = false;
    grouped_ = true;
}

void submission_list::reserve(std::size_t transforms, std::size_t jobs) {
    jobs_.reserve(jobs);
    transforms_.reserve(transforms);
    for (auto* v : {&sx_, &sy_, &sz_, &sr_}) v->reserve(transforms);
    job_begin_.reserve(transforms);
    job_count_.reserve(transforms);
}

}  // namespace pace
