#include "pace/frame/job_groups.hpp"

#include <algorithm>

#include "pace/base/hash.hpp"

namespace pace {

namespace {

std::uint64_t hash_job(const group_job& j, std::uint64_t h) {
    h = fnv1a_value(j.mesh.index, h);
    h = fnv1a_value(j.mesh.generation, h);
    h = fnv1a_value(j.material.index, h);
    h = fnv1a_value(j.material.generation, h);
    h = fnv1a_value(j.submesh, h);
    h = fnv1a_value(j.material_key, h);
    h = fnv1a_value(j.translucent, h);
    return fnv1a_value(j.contexts, h);
}

}  // namespace

void job_groups::clear() {
    jobs_.clear();
    groups_.assign(1, group{.hash = fnv_offset});
    by_hash_.clear();
    by_hash_.emplace(fnv_offset, empty);
}

std::uint32_t job_groups::with(std::uint32_t from, const group_job& job) {
    for (const auto& [j, to] : groups_[from].next)
        if (j == job) return to;
    const std::uint64_t h = hash_job(job, groups_[from].hash);
    const std::span<const group_job> base = jobs(from);
    std::uint32_t found = std::uint32_t(-1);
    for (auto [it, end] = by_hash_.equal_range(h); it != end && found == std::uint32_t(-1); ++it) {
        const std::span<const group_job> c = jobs(it->second);
        if (c.size() == base.size() + 1 && std::equal(base.begin(), base.end(), c.begin()) && c.back() == job)
            found = it->second;
    }
    if (found == std::uint32_t(-1)) {
        found = size();
        const auto first = static_cast<std::uint32_t>(jobs_.size());
        const std::uint32_t from_first = groups_[from].first;
        jobs_.reserve(jobs_.size() + base.size() + 1);  // base points into jobs_: copy by index
        for (std::size_t k = 0; k < base.size(); ++k) jobs_.push_back(jobs_[from_first + k]);
        jobs_.push_back(job);
        groups_.push_back({first, static_cast<std::uint32_t>(base.size() + 1), h, {}});
        by_hash_.emplace(h, found);
    }
    groups_[from].next.emplace_back(job, found);
    return found;
}

}  // namespace pace
