/// \file
/// Instance sets: crowds as data the application owns and updates in place.
/// 
/// A set draws one crowd model (its LOD levels, each a mesh, and its material variants) many
/// times. Each instance's state is structure-of-arrays (position, rotation, uniform scale, tint,
/// variant, animation), dense in [0, size()): the application writes any of it every frame through the
/// spans, from as many threads as it likes, without locks (each element is written by one
/// thread; nothing else runs on the set meanwhile). The render queue culls and draws straight
/// from these arrays: nothing is resubmitted, copied whole or allocated per frame; the one copy
/// is each visible instance's record, built while it is written into the instance buffer.
/// 
/// The arrays live in one block: the set's own memory, or memory a device reads in place
/// (renderer::place_on_device: GPU culling then reads them where the application wrote them, with
/// no copy). A placed set keeps one region of arrays per frame the device may still read; each
/// frame writes its own region, so frame N + 1's writes never reach what frame N reads. Writing in
/// place (positions(), ...) works there too: the set first brings the frame's region up to date
/// (a copy of that array). A writer that computes each element anew from the last frame's
/// (rewrite_positions(), ...) writes the new region whole and nothing is copied.
/// 
/// Instances have stable ids: add() returns one, remove() swaps the last instance into the
/// removed one's place (O(1)); index_of() says where an id's state is now. A removed id stays
/// invalid (its generation moves on).
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <span>
#include <tuple>
#include <vector>

#include "pace/frame/bounding_sphere.hpp"
#include "pace/frame/instance_arrays.h"
#include "pace/base/handle.hpp"
#include "pace/frame/job_groups.hpp"
#include "pace/frame/lod.hpp"
#include "pace/device/instance_record.hpp"
#include "pace/base/math.hpp"
#include "pace/base/result.hpp"

namespace pace {

class scene_database;

/// One level of detail: a mesh and its materials, drawn beyond a projected size.
struct lod_level {
    mesh_handle mesh{};  ///< the level's mesh
    float min_pixels = 0.0f;   ///< drawn while the projected diameter is at least this (lod.hpp)
    /// Drawn with these for every submesh, one per variant (an impostor's atlas of each), or one
    /// for all variants; none: the variant's material (or the mesh's own).
    std::vector<material_handle> materials{};
    /// Drawn front to back (true), or in the set's own order without a depth to sort by: for a
    /// level of few pixels an instance (an impostor, a far mesh) whose draws the depth test
    /// orders alike, the sort being what would cost. Levels with translucent jobs sort anyway.
    bool depth_sorted = true;
};

/// What an instance set draws: its levels, finest first, an optional impostor and variants.
struct crowd_model {
    std::vector<lod_level> levels{};           ///< finest first, at least one
    std::vector<material_handle> variants{};   ///< per-instance choice; none: the meshes' own materials
    /// Per variant, the meshes' own materials whose submeshes it leaves out: the attachments
    /// (a hat, a bag, a sword, each its own material, skinned to a joint) other variants wear.
    /// Fewer entries than variants: the rest leave nothing out. Matched against each submesh's
    /// own material, so levels that simplified a submesh away agree.
    std::vector<std::vector<material_handle>> hidden{};
    float hysteresis = 0.1f;                 ///< the band around each threshold (lod.hpp)
};

/// The state of one instance of a set: position, rotation, scale, tint, variant and animation.
struct instance_state {
    glm::vec3 position{0.0f};  ///< world space
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  ///< x y z w, glm's order
    float scale = 1.0f;  ///< uniform
    std::uint32_t tint = 0xffffffffu;  ///< RGBA8 (pack_tint)
    std::uint8_t variant = 0;          ///< index into crowd_model::variants (0 when there are none)
    instance_animation animation{};    ///< what a skinned model plays (instance_record.hpp)
};

class instance_set;

/// Memory a device reads a set's state from in place (renderer::place_on_device): blocks of
/// regions() regions, each the set's arrays for its capacity (instance_set::layout).
class instance_memory {
public:
    virtual ~instance_memory() = default;
    /// Regions a block holds (the device's frames in flight and one).
    virtual std::uint32_t regions() const = 0;
    /// A block of `bytes` (aligned to 256), or the error why not.
    virtual result<std::byte*> allocate(std::size_t bytes) = 0;
    /// A block the set no longer uses (it grew, or left): freed once no frame in flight reads it.
    virtual void release(std::byte* block) = 0;
    /// The set moved to another object, or is gone (to == nullptr).
    virtual void moved(const instance_set* from, instance_set* to) = 0;
};

/// Last frame's state and this frame's to write, element by element (next[i] from last[i]): the
/// same memory for a set that is not placed.
template <class T>
struct rewrite {
    std::span<const T> last{};  ///< last frame's state, element by element
    std::span<T> next{};  ///< this frame's, to write whole
};

struct instance_tag {};
/// An instance of an instance_set: stable across removals of others (handle.hpp).
using instance_id = handle<instance_tag>;

/// Application-owned per-instance state, updated in place, culled and drawn without resubmission.
class instance_set {
public:
    /// Where the state lives (for renderer::place_on_device and GPU culling).
    enum array : std::uint8_t {
#define PACE_ARRAY_ENUM(name, plural, bytes) name,
        PACE_INSTANCE_ARRAYS(PACE_ARRAY_ENUM)
#undef PACE_ARRAY_ENUM
    };
#define PACE_ARRAY_COUNT(name, plural, bytes) +1
    static constexpr std::uint32_t arrays = 0 PACE_INSTANCE_ARRAYS(PACE_ARRAY_COUNT);  ///< Arrays in instance_arrays.h.
#undef PACE_ARRAY_COUNT
    /// The bytes of one element of each array (instance_arrays.h's third column).
    static constexpr std::size_t element_bytes[arrays] = {
#define PACE_ARRAY_BYTES(name, plural, bytes) bytes,
        PACE_INSTANCE_ARRAYS(PACE_ARRAY_BYTES)
#undef PACE_ARRAY_BYTES
    };
    /// Byte offsets of each array in a region of `capacity` instances (a multiple of 64): the
    /// arrays in instance_arrays.h's order, each padded to whole words; and the region's size
    /// (a multiple of 256).
    static constexpr std::size_t offset_of(array a, std::uint32_t capacity) {
        std::size_t at = 0;
        for (std::uint32_t b = 0; b < a; ++b) at += (element_bytes[b] * capacity + 3) / 4 * 4;
        return at;
    }
    /// The bytes of one region of `capacity` instances (a multiple of 256).
    static constexpr std::size_t region_bytes(std::uint32_t capacity) {
        const std::size_t bytes = offset_of(array(arrays - 1), capacity) + element_bytes[arrays - 1] * capacity;
        return (bytes + 255) / 256 * 256;
    }
    /// Every array's mask of fresh regions when region `region` alone holds the state.
    static constexpr std::array<std::uint8_t, arrays> fresh_in(std::uint32_t region) {
        std::array<std::uint8_t, arrays> mask{};
        mask.fill(std::uint8_t(1u << region));
        return mask;
    }
    /// The type of array a's elements: instance_state's field of that name.
    template <std::size_t a>
    using element = std::tuple_element_t<a, decltype(std::tuple{
#define PACE_ARRAY_TYPE(name, plural, bytes) std::declval<instance_state>().name,
        PACE_INSTANCE_ARRAYS(PACE_ARRAY_TYPE)
#undef PACE_ARRAY_TYPE
    })>;
#define PACE_ARRAY_SIZE(name, plural, bytes) \
    static_assert(sizeof(element<name>) == bytes, #name ": instance_arrays.h's bytes are its type's size");
    PACE_INSTANCE_ARRAYS(PACE_ARRAY_SIZE)
#undef PACE_ARRAY_SIZE

    /// Checks the model against the scene: live meshes with geometry, thresholds in order, live
    /// materials, at most 256 variants.
    static result<instance_set> create(const scene_database& scene, const crowd_model& model);

    /// Adds an instance with `state`; its id stays valid until it is removed.
    instance_id add(const instance_state& state);
    /// Removes an instance: the last one takes its index (ids stay valid).
    status remove(instance_id id);
    /// Where the id's state is in the arrays now; an error for a removed or unknown id.
    result<std::uint32_t> index_of(instance_id id) const;
    /// The id of the instance at `index` now.
    instance_id id_at(std::uint32_t index) const { return {slot_of_[index], generation_[slot_of_[index]]}; }
    /// Instances.
    std::uint32_t size() const { return size_; }
    /// Makes room for `instances` without growing the arrays again.
    void reserve(std::size_t instances);
    /// Removes every instance (their ids go stale).
    void clear();

    /// Takes the other's instances and arrays; the other is empty after.
    instance_set(instance_set&& other) noexcept;
    /// Takes the other's instances and arrays; the other is empty after.
    instance_set& operator=(instance_set&& other) noexcept;
    ~instance_set();

    /// The state, in place. Each writable span moves version() on: a copy of the arrays elsewhere
    /// (GPU culling's, gpu_culling.hpp) is renewed when the version it holds is not the set's, so
    /// take the spans again in every frame that writes through them (and, for a placed set, that
    /// reads them: each frame has its region).
    /// positions(), rotations(), scales(), tints(), variants(), animations(): one per array of
    /// instance_arrays.h, the type of instance_state's field.
#define PACE_ARRAY_SPANS(name, plural, bytes)                                                   \
    std::span<element<name>> plural() { return touched<element<name>>(name); }                 \
    std::span<const element<name>> plural() const { return latest<element<name>>(name); }
    PACE_INSTANCE_ARRAYS(PACE_ARRAY_SPANS)
#undef PACE_ARRAY_SPANS
    /// The state of the last frame, and this frame's to write whole (every element, next[i]
    /// from last[i] alone): no copy in a placed set. Take each once a frame, from one thread
    /// (workers then share the spans); it moves version() on like a writable span.
#define PACE_ARRAY_REWRITE(name, plural, bytes) \
    rewrite<element<name>> rewrite_##plural() { return rewritten<element<name>>(name); }
    PACE_INSTANCE_ARRAYS(PACE_ARRAY_REWRITE)
#undef PACE_ARRAY_REWRITE

    /// Drawing options: with LOD off every instance draws level 0; showing levels replaces each
    /// instance's tint by its level's colour (level_color).
    bool lod = true;
    bool show_levels = false;  ///< replace each tint by the level's colour
    /// The colour levels are shown in (distinct, exact in RGBA8).
    static std::uint32_t level_color(std::uint32_t level);

    /// Moves on with every change (add, remove, clear, a writable span taken).
    std::uint64_t version() const { return std::atomic_ref(version_).load(std::memory_order_relaxed); }
    /// Moves on when instances change places (remove, clear): state kept per index elsewhere (a
    /// GPU copy of each instance's last LOD level) no longer belongs to the same instances.
    std::uint64_t reorders() const { return reorders_; }

    /// What the queue reads.
    const lod_thresholds& thresholds() const { return thresholds_; }
    /// The model's levels of detail.
    std::uint32_t level_count() const { return thresholds_.count; }
    /// The model's material variants (at least one).
    std::uint32_t variant_count() const { return variant_count_; }
    /// The model's bounding sphere (all levels), in the instance's own space: scaled, rotated and
    /// moved with it for culling.
    const bounding_sphere& bounds() const { return bounds_; }
    /// The job groups of (level, variant): jobs(group_of(level, variant)) are what one instance draws.
    const job_groups& groups() const { return groups_; }
    /// The job group instances of `level` and `variant` draw.
    std::uint32_t group_of(std::uint32_t level, std::uint32_t variant) const {
        return group_of_[level * variant_count_ + variant];
    }
    /// Whether the level's instances are drawn front to back (lod_level::depth_sorted).
    bool depth_sorted(std::uint32_t level) const { return (unsorted_levels_ >> level & 1u) == 0; }
    /// Triangles of one instance at each level (all submeshes).
    std::uint64_t triangles(std::uint32_t level) const { return triangles_[level]; }
    /// The level each instance drew last, as one render pass selected it (the hysteresis state),
    /// one array per pass index, made on first use; passes use theirs side by side.
    std::span<std::uint8_t> levels_of_pass(std::uint8_t pass) const;

    /// Moves the state into blocks of `memory` (null: back into the set's own), the current region
    /// `region`; an error (a block that could not be had) leaves it where it was.
    status place(instance_memory* memory, std::uint32_t region);
    /// Whether the state lives in memory a device reads in place.
    bool placed() const { return memory_ != nullptr; }
    /// The region the next frame writes and reads (frame % regions()).
    void select_region(std::uint32_t region) { current_ = region; }
    /// The arrays of a set, in host memory or in memory the device reads in place.
    struct storage {
        const std::byte* block = nullptr;  ///< the block of every region
        std::uint32_t capacity = 0;  ///< instances each region holds
        std::size_t region_offset = 0;  ///< of the current region in the block
    };
    /// Brings every array of the current region up to date (copies what a frame in place since
    /// left behind) and says where it is: what a device reads this frame.
    storage settled() const;

private:
    instance_set() = default;
    /// Spans are taken from several threads at once (each writes its own elements): the count
    /// moves atomically.
    void bump() const { std::atomic_ref(version_).fetch_add(1, std::memory_order_relaxed); }
    template <class T>
    T* at(array a, std::uint32_t region) const {
        return reinterpret_cast<T*>(block_ + region * region_bytes(capacity_) + offset_of(a, capacity_));
    }
    /// Each array's `fresh_` mask: the regions holding its latest state.
    std::uint8_t fresh(array a) const { return std::atomic_ref(fresh_[a]).load(std::memory_order_acquire); }
    void set_fresh(array a, std::uint8_t mask) const { std::atomic_ref(fresh_[a]).store(mask, std::memory_order_release); }
    std::uint32_t latest_region(array a) const;
    void settle(array a) const;  ///< the current region's array made the latest
    void settle_all() const;
    template <class T>
    std::span<T> touched(array a) {
        bump();
        settle(a);
        set_fresh(a, std::uint8_t(1u << current_));  // written here: other regions fall behind
        return {at<T>(a, current_), size_};
    }
    template <class T>
    std::span<const T> latest(array a) const {
        return {at<const T>(a, latest_region(a)), size_};
    }
    template <class T>
    rewrite<T> rewritten(array a) {
        bump();
        const std::uint32_t from = latest_region(a);
        set_fresh(a, std::uint8_t(1u << current_));
        return {{at<const T>(a, from), size_}, {at<T>(a, current_), size_}};
    }
    /// A block of `regions` regions for `capacity` instances from `memory` (null: the set's own),
    /// the latest state copied into region `region`, the old block given back.
    status move_block(instance_memory* memory, std::uint32_t regions, std::uint32_t capacity, std::uint32_t region);
    status grow(std::uint32_t capacity);  ///< room for `capacity` instances, the state kept
    void release_block();

    mutable std::uint64_t version_ = 0;
    std::uint64_t reorders_ = 0;

    std::byte* block_ = nullptr;          ///< regions_ regions of region_bytes(capacity_)
    std::unique_ptr<std::byte[]> own_;    ///< the block when not placed
    instance_memory* memory_ = nullptr;   ///< where the block is from when placed
    std::uint32_t size_ = 0, capacity_ = 0, regions_ = 1, current_ = 0;
    mutable std::array<std::uint8_t, arrays> fresh_ = fresh_in(0);
    std::vector<std::uint32_t> slot_of_;     ///< dense index -> id slot
    std::vector<std::uint32_t> dense_of_;    ///< id slot -> dense index
    std::vector<std::uint32_t> generation_;  ///< id slot -> generation (whether it is live: dense_of_)
    std::vector<std::uint32_t> free_slots_;

    lod_thresholds thresholds_;
    std::uint32_t variant_count_ = 1;
    bounding_sphere bounds_;
    job_groups groups_;
    std::vector<std::uint32_t> group_of_;
    std::array<std::uint64_t, max_lod_levels> triangles_{};
    std::uint32_t unsorted_levels_ = 0;  ///< bit l: level l is not depth sorted

    struct level_store {
        std::mutex mutex{};
        std::vector<std::unique_ptr<std::vector<std::uint8_t>>> by_pass{};
    };
    std::unique_ptr<level_store> levels_ = std::make_unique<level_store>();
    std::unique_ptr<std::mutex> settle_mutex_ = std::make_unique<std::mutex>();  ///< copies between regions
};

}  // namespace pace
