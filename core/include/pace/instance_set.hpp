// Instance sets: crowds as data the application owns and updates in place.
//
// A set draws one crowd model (its LOD levels, each a mesh, and its material variants) many
// times. Each instance's state is structure-of-arrays (position, rotation, uniform scale, tint,
// variant, animation), dense in [0, size()): the application writes any of it every frame through the
// spans, from as many threads as it likes, without locks (each element is written by one
// thread; nothing else runs on the set meanwhile). The render queue culls and draws straight
// from these arrays: nothing is resubmitted, copied whole or allocated per frame; the one copy
// is each visible instance's record, built while it is written into the instance buffer.
//
// Instances have stable ids: add() returns one, remove() swaps the last instance into the
// removed one's place (O(1)); index_of() says where an id's state is now. A removed id stays
// invalid (its generation moves on).
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

#include "pace/bounding_sphere.hpp"
#include "pace/handle.hpp"
#include "pace/job_groups.hpp"
#include "pace/lod.hpp"
#include "pace/instance_record.hpp"
#include "pace/math.hpp"
#include "pace/result.hpp"

namespace pace {

class scene_database;

struct lod_level {
    mesh_handle mesh;
    float min_pixels = 0.0f;   // drawn while the projected diameter is at least this (lod.hpp)
    // Drawn with these for every submesh, one per variant (an impostor's atlas of each), or one
    // for all variants; none: the variant's material (or the mesh's own).
    std::vector<material_handle> materials;
};

struct crowd_model {
    std::vector<lod_level> levels;           // finest first, at least one
    std::vector<material_handle> variants;   // per-instance choice; none: the meshes' own materials
    float hysteresis = 0.1f;                 // the band around each threshold (lod.hpp)
};

struct instance_state {
    glm::vec3 position{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    float scale = 1.0f;
    std::uint32_t tint = 0xffffffffu;  // RGBA8 (pack_tint)
    std::uint8_t variant = 0;          // index into crowd_model::variants (0 when there are none)
    instance_animation animation{};    // what a skinned model plays (instance_record.hpp)
};

struct instance_tag {};
using instance_id = handle<instance_tag>;

class instance_set {
public:
    // Checks the model against the scene: live meshes with geometry, thresholds in order, live
    // materials, at most 256 variants.
    static result<instance_set> create(const scene_database& scene, const crowd_model& model);

    instance_id add(const instance_state& state);
    status remove(instance_id id);
    // Where the id's state is in the arrays now; an error for a removed or unknown id.
    result<std::uint32_t> index_of(instance_id id) const;
    instance_id id_at(std::uint32_t index) const { return {slot_of_[index], generation_[slot_of_[index]]}; }
    std::uint32_t size() const { return static_cast<std::uint32_t>(positions_.size()); }
    void reserve(std::size_t instances);
    void clear();

    // The state, in place. Each writable span moves version() on: a copy of the arrays elsewhere
    // (GPU culling's, gpu_culling.hpp) is renewed when the version it holds is not the set's, so
    // take the spans again in every frame that writes through them.
    std::span<glm::vec3> positions() { return touched(positions_); }
    std::span<glm::quat> rotations() { return touched(rotations_); }
    std::span<float> scales() { return touched(scales_); }
    std::span<std::uint32_t> tints() { return touched(tints_); }
    std::span<std::uint8_t> variants() { return touched(variants_); }
    std::span<instance_animation> animations() { return touched(animations_); }
    std::span<const glm::vec3> positions() const { return positions_; }
    std::span<const glm::quat> rotations() const { return rotations_; }
    std::span<const float> scales() const { return scales_; }
    std::span<const std::uint32_t> tints() const { return tints_; }
    std::span<const std::uint8_t> variants() const { return variants_; }
    std::span<const instance_animation> animations() const { return animations_; }

    // Drawing options: with LOD off every instance draws level 0; showing levels replaces each
    // instance's tint by its level's colour (level_color).
    bool lod = true;
    bool show_levels = false;
    static std::uint32_t level_color(std::uint32_t level);

    // Moves on with every change (add, remove, clear, a writable span taken).
    std::uint64_t version() const { return std::atomic_ref(version_).load(std::memory_order_relaxed); }
    // Moves on when instances change places (remove, clear): state kept per index elsewhere (a
    // GPU copy of each instance's last LOD level) no longer belongs to the same instances.
    std::uint64_t reorders() const { return reorders_; }

    // What the queue reads.
    const lod_thresholds& thresholds() const { return thresholds_; }
    std::uint32_t level_count() const { return thresholds_.count; }
    std::uint32_t variant_count() const { return variant_count_; }
    // The model's bounding sphere (all levels), in the instance's own space: scaled, rotated and
    // moved with it for culling.
    const bounding_sphere& bounds() const { return bounds_; }
    // The job groups of (level, variant): jobs(group_of(level, variant)) are what one instance draws.
    const job_groups& groups() const { return groups_; }
    std::uint32_t group_of(std::uint32_t level, std::uint32_t variant) const {
        return group_of_[level * variant_count_ + variant];
    }
    // Triangles of one instance at each level (all submeshes).
    std::uint64_t triangles(std::uint32_t level) const { return triangles_[level]; }
    // The level each instance drew last, as one render pass selected it (the hysteresis state),
    // one array per pass index, made on first use; passes use theirs side by side.
    std::span<std::uint8_t> levels_of_pass(std::uint8_t pass) const;

private:
    instance_set() = default;
    // Spans are taken from several threads at once (each writes its own elements): the count
    // moves atomically.
    template <class T>
    std::span<T> touched(std::vector<T>& v) {
        std::atomic_ref(version_).fetch_add(1, std::memory_order_relaxed);
        return v;
    }
    mutable std::uint64_t version_ = 0;
    std::uint64_t reorders_ = 0;

    std::vector<glm::vec3> positions_;
    std::vector<glm::quat> rotations_;
    std::vector<float> scales_;
    std::vector<std::uint32_t> tints_;
    std::vector<std::uint8_t> variants_;
    std::vector<instance_animation> animations_;
    std::vector<std::uint32_t> slot_of_;     // dense index -> id slot
    std::vector<std::uint32_t> dense_of_;    // id slot -> dense index
    std::vector<std::uint32_t> generation_;  // id slot -> generation (whether it is live: dense_of_)
    std::vector<std::uint32_t> free_slots_;

    lod_thresholds thresholds_;
    std::uint32_t variant_count_ = 1;
    bounding_sphere bounds_;
    job_groups groups_;
    std::vector<std::uint32_t> group_of_;
    std::array<std::uint64_t, max_lod_levels> triangles_{};

    struct level_store {
        std::mutex mutex;
        std::vector<std::unique_ptr<std::vector<std::uint8_t>>> by_pass;
    };
    std::unique_ptr<level_store> levels_ = std::make_unique<level_store>();
};

}  // namespace pace
