/// \file
/// Job groups: the distinct job lists of a submission list's transforms. A crowd is many
/// transforms with the same jobs (one per submesh of the same mesh, with the same materials), so
/// the render queue sorts one entry per visible transform and expands a group's jobs only when it
/// forms batches. Group 0 has no jobs; a transform's group grows job by job (with), each step a
/// lookup in the last group's transitions, so submitting a crowd interns nothing new after its
/// first instance.
#pragma once

#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "pace/frame/render_job.hpp"

namespace pace {

/// A job as its group holds it: a render job without its transform and key.
struct group_job {
    mesh_handle mesh{};  ///< what it draws
    material_handle material{};  ///< with what
    std::uint32_t submesh = 0;  ///< which submesh of the mesh
    std::uint16_t material_key = 0;  ///< the material's part of the sort key
    bool translucent = false;  ///< drawn after opaque jobs, back to front
    std::uint8_t contexts = 0;  ///< the material_context bits it draws in

    /// The group job of a render job.
    static group_job of(const render_job& j) {
        return {j.mesh, j.material, j.submesh, j.material_key, j.translucent, j.contexts};
    }
    /// Same job.
    bool operator==(const group_job&) const = default;
};

/// The distinct job lists of a list's transforms, interned once.
class job_groups {
public:
    static constexpr std::uint32_t empty = 0;  ///< The group of no jobs.

    job_groups() { clear(); }

    /// The group whose jobs are those of `from` followed by `job`.
    std::uint32_t with(std::uint32_t from, const group_job& job);
    /// The jobs of `group`, in order.
    std::span<const group_job> jobs(std::uint32_t group) const {
        return {jobs_.data() + groups_[group].first, groups_[group].count};
    }
    /// Groups interned.
    std::uint32_t size() const { return static_cast<std::uint32_t>(groups_.size()); }
    /// Forgets every group but the empty one.
    void clear();

private:
    struct group {
        std::uint32_t first = 0, count = 0;  ///< its jobs in jobs_
        std::uint64_t hash = 0;
        std::vector<std::pair<group_job, std::uint32_t>> next{};  ///< transitions seen: job -> group
    };
    std::vector<group_job> jobs_;
    std::vector<group> groups_;
    std::unordered_multimap<std::uint64_t, std::uint32_t> by_hash_;
};

}  // namespace pace
