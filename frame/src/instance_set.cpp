#include "pace/frame/instance_set.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <string>

#include "pace/base/log.hpp"

#include "pace/frame/scene_database.hpp"

namespace pace {

namespace {

constexpr std::uint32_t no_index = std::uint32_t(-1);

// The next generation of a slot, skipping 0 (never valid) on wrap, as handle_pool does.
std::uint32_t next_generation(std::uint32_t g) { return g + 1 == 0 ? 1 : g + 1; }

// The smallest sphere of the two given that holds both (or one of them, if it holds the other).
bounding_sphere merge(const bounding_sphere& a, const bounding_sphere& b) {
    const glm::vec3 d = b.center - a.center;
    const float dist = glm::length(d);
    if (dist + b.radius <= a.radius) return a;
    if (dist + a.radius <= b.radius) return b;
    const float radius = 0.5f * (dist + a.radius + b.radius);
    return {a.center + d * ((radius - a.radius) / dist), radius};
}

}  // namespace

result<instance_set> instance_set::create(const scene_database& scene, const crowd_model& model) {
    if (model.levels.empty()) return make_error(log_code::invalid_argument, "instance_set: the crowd model has no levels");
    if (model.variants.size() > 256)
        return make_error(log_code::out_of_range, "instance_set: " + std::to_string(model.variants.size()) +
                                                      " material variants (at most 256)");
    std::vector<float> thresholds;
    for (const lod_level& l : model.levels) thresholds.push_back(l.min_pixels);
    auto t = lod_thresholds::make(thresholds, model.hysteresis);
    if (!t) return make_error(t.err().code, "instance_set: " + t.err().message);

    instance_set set;
    set.thresholds_ = *t;
    set.variant_count_ = std::max<std::uint32_t>(1, std::uint32_t(model.variants.size()));
    if (model.hidden.size() > set.variant_count_)
        return make_error(log_code::invalid_argument, "instance_set: hidden materials for " + std::to_string(model.hidden.size()) +
                                                          " variants of " + std::to_string(set.variant_count_));
    for (std::size_t v = 0; v < model.variants.size(); ++v)
        if (model.variants[v].valid() && !scene.get(model.variants[v]))
            return make_error(log_code::stale_handle, "instance_set: material variant " + std::to_string(v) + " is not live");
    for (std::uint32_t level = 0; level < model.levels.size(); ++level) {
        const lod_level& l = model.levels[level];
        const mesh* m = scene.get(l.mesh);
        const std::string which = "instance_set: level " + std::to_string(level);
        if (!m) return make_error(log_code::stale_handle, which + ": mesh is not live");
        if (m->submeshes.empty()) return make_error(log_code::invalid_argument, which + ": mesh '" + m->name + "' has no geometry");
        for (material_handle mh : l.materials)
            if (!scene.get(mh)) return make_error(log_code::stale_handle, which + ": a level material is not live");
        if (l.materials.size() > 1 && l.materials.size() != set.variant_count_)
            return make_error(log_code::invalid_argument, which + ": " + std::to_string(l.materials.size()) +
                                                              " materials for " + std::to_string(set.variant_count_) +
                                                              " variants (one, or one per variant)");
        set.bounds_ = level == 0 ? m->bounds : merge(set.bounds_, m->bounds);
        for (const submesh& sm : m->submeshes) set.triangles_[level] += sm.index_count / 3;
        if (!l.depth_sorted) set.unsorted_levels_ |= 1u << level;
        for (std::uint32_t v = 0; v < set.variant_count_; ++v) {
            const material_handle variant = v < model.variants.size() ? model.variants[v] : material_handle{};
            const material_handle level = l.materials.empty() ? material_handle{} : l.materials[std::min<std::size_t>(v, l.materials.size() - 1)];
            std::uint32_t g = job_groups::empty;
            const std::vector<material_handle>* hides = v < model.hidden.size() ? &model.hidden[v] : nullptr;
            for (std::uint32_t s = 0; s < m->submeshes.size(); ++s) {
                if (hides && std::find(hides->begin(), hides->end(), m->submeshes[s].material) != hides->end()) continue;
                const material_handle mh = level.valid() ? level : variant.valid() ? variant : m->submeshes[s].material;
                const material* mat = scene.get(mh);
                if (!mat) return make_error(log_code::stale_handle, which + ": submesh " + std::to_string(s) + "'s material is not live");
                if (mh != m->submeshes[s].material)  // the mesh's own were checked when it was added
                    if (status fits = scene.check_fits(m->format, m->name, mh); !fits)
                        return make_error(fits.err().code, which + ": " + fits.err().message);
                g = set.groups_.with(g, {l.mesh, mh, s, mat->sort_id, mat->translucent, mat->contexts});
            }
            set.group_of_.push_back(g);
        }
    }
    return set;
}

instance_set::instance_set(instance_set&& o) noexcept { *this = std::move(o); }

instance_set& instance_set::operator=(instance_set&& o) noexcept {
    if (this == &o) return *this;
    release_block();
    lod = o.lod, show_levels = o.show_levels;
    version_ = o.version_, reorders_ = o.reorders_;
    block_ = std::exchange(o.block_, nullptr);
    own_ = std::move(o.own_);
    memory_ = std::exchange(o.memory_, nullptr);
    size_ = std::exchange(o.size_, 0), capacity_ = std::exchange(o.capacity_, 0);
    regions_ = std::exchange(o.regions_, 1), current_ = std::exchange(o.current_, 0);
    fresh_ = std::exchange(o.fresh_, fresh_in(0));
    slot_of_ = std::move(o.slot_of_), dense_of_ = std::move(o.dense_of_);
    generation_ = std::move(o.generation_), free_slots_ = std::move(o.free_slots_);
    thresholds_ = o.thresholds_, variant_count_ = o.variant_count_, bounds_ = o.bounds_;
    groups_ = std::move(o.groups_), group_of_ = std::move(o.group_of_), triangles_ = o.triangles_;
    unsorted_levels_ = o.unsorted_levels_;
    levels_ = std::move(o.levels_);
    settle_mutex_ = std::move(o.settle_mutex_);
    o.levels_ = std::make_unique<level_store>();
    o.settle_mutex_ = std::make_unique<std::mutex>();
    if (memory_) memory_->moved(&o, this);
    return *this;
}

instance_set::~instance_set() { release_block(); }

void instance_set::release_block() {
    if (memory_) {
        if (block_) memory_->release(block_);
        memory_->moved(this, nullptr);
    }
    memory_ = nullptr;
    block_ = nullptr;
    own_.reset();
}

std::uint32_t instance_set::latest_region(array a) const {
    const std::uint8_t mask = fresh(a);
    if (mask & (1u << current_)) return current_;
    return mask ? std::uint32_t(std::countr_zero(mask)) : current_;
}

void instance_set::settle(array a) const {
    if (fresh(a) & (1u << current_)) return;  // the common case: no lock
    std::lock_guard lock(*settle_mutex_);
    const std::uint8_t mask = fresh(a);
    if (mask & (1u << current_)) return;
    const std::uint32_t from = latest_region(a);
    if (size_ > 0) std::memcpy(at<std::byte>(a, current_), at<const std::byte>(a, from), size_ * element_bytes[a]);
    set_fresh(a, std::uint8_t(mask | (1u << current_)));
}

void instance_set::settle_all() const {
    for (std::uint32_t a = 0; a < arrays; ++a) settle(array(a));
}

instance_set::storage instance_set::settled() const {
    settle_all();
    return {block_, capacity_, current_ * region_bytes(capacity_)};
}

status instance_set::move_block(instance_memory* memory, std::uint32_t regions, std::uint32_t capacity, std::uint32_t region) {
    const std::size_t bytes = regions * region_bytes(capacity);
    std::byte* block = nullptr;
    std::unique_ptr<std::byte[]> own;
    if (memory) {
        auto b = memory->allocate(bytes);
        if (!b) return b.err();
        block = *b;
    } else {
        own = std::make_unique<std::byte[]>(bytes);
        block = own.get();
    }
    // Each array's latest state into the new block's region; the old block goes back.
    for (std::uint32_t a = 0; a < arrays && size_ > 0; ++a)
        std::memcpy(block + region * region_bytes(capacity) + offset_of(array(a), capacity),
                    at<const std::byte>(array(a), latest_region(array(a))), size_ * element_bytes[a]);
    if (memory_ && block_) memory_->release(block_);
    if (memory_ && memory_ != memory) memory_->moved(this, nullptr);
    block_ = block;
    own_ = std::move(own);
    memory_ = memory;
    capacity_ = capacity;
    regions_ = regions;
    current_ = region;
    fresh_.fill(std::uint8_t(1u << current_));
    return {};
}

status instance_set::grow(std::uint32_t wanted) {
    return move_block(memory_, regions_, std::max<std::uint32_t>(64, (wanted + 63) / 64 * 64), current_);
}

status instance_set::place(instance_memory* memory, std::uint32_t region) {
    if (memory == memory_) {
        if (memory) current_ = region;
        return {};
    }
    const std::uint32_t regions = memory ? memory->regions() : 1;
    if (regions == 0 || regions > 8 || region >= regions)
        return make_error(log_code::invalid_argument, "instance_set: " + std::to_string(regions) +
                                                          " regions (1 to 8), region " + std::to_string(region));
    return move_block(memory, regions, std::max<std::uint32_t>(64, (std::max(size_, capacity_) + 63) / 64 * 64), region);
}

instance_id instance_set::add(const instance_state& state) {
    settle_all();
    if (size_ == capacity_)
        if (status s = grow(capacity_ * 2); !s) {
            // The device's memory is spent: the set goes on in its own (GPU culling copies it).
            log(log_level::warning, s.err().code, "instance_set: " + s.err().message + "; the state moves out of device memory");
            (void)place(nullptr, 0);
            (void)grow(capacity_ * 2);  // in the set's own memory: only allocation itself can fail there
        }
    std::uint32_t slot;
    if (!free_slots_.empty()) {
        slot = free_slots_.back();
        free_slots_.pop_back();
    } else {
        slot = static_cast<std::uint32_t>(generation_.size());
        generation_.push_back(0);
        dense_of_.push_back(no_index);
    }
    generation_[slot] = next_generation(generation_[slot]);
    const std::uint32_t i = size_;
    dense_of_[slot] = i;
    slot_of_.push_back(slot);
    instance_state kept = state;
    if (kept.variant >= variant_count_) kept.variant = 0;
#define PACE_ARRAY_ADD(name, plural, bytes) at<element<name>>(name, current_)[i] = kept.name;
    PACE_INSTANCE_ARRAYS(PACE_ARRAY_ADD)
#undef PACE_ARRAY_ADD
    ++size_;
    fresh_.fill(std::uint8_t(1u << current_));
    for (auto& levels : levels_->by_pass)
        if (levels) levels->push_back(no_level);
    ++version_;
    return {slot, generation_[slot]};
}

result<std::uint32_t> instance_set::index_of(instance_id id) const {
    if (!id.valid() || id.index >= generation_.size())
        return make_error(log_code::invalid_handle, "instance_set: no instance with id " + std::to_string(id.index) + ":" +
                                                        std::to_string(id.generation));
    if (generation_[id.index] != id.generation || dense_of_[id.index] == no_index)
        return make_error(log_code::stale_handle, "instance_set: instance " + std::to_string(id.index) + ":" +
                                                      std::to_string(id.generation) + " was removed");
    return dense_of_[id.index];
}

status instance_set::remove(instance_id id) {
    auto at_index = index_of(id);
    if (!at_index) return at_index.err();
    const std::uint32_t i = *at_index, last = size_ - 1;
    // The last instance moves into the gap: every array, and each pass's level.
    settle_all();
    for (std::uint32_t a = 0; a < arrays; ++a) {
        std::byte* base = at<std::byte>(array(a), current_);
        std::memmove(base + i * element_bytes[a], base + last * element_bytes[a], element_bytes[a]);
    }
    --size_;
    fresh_.fill(std::uint8_t(1u << current_));
    auto move_last = [&](auto& v) {
        v[i] = v[last];
        v.pop_back();
    };
    for (auto& levels : levels_->by_pass)
        if (levels) move_last(*levels);
    dense_of_[slot_of_[last]] = i;
    move_last(slot_of_);
    dense_of_[id.index] = no_index;
    generation_[id.index] = next_generation(generation_[id.index]);  // the id goes stale
    free_slots_.push_back(id.index);
    ++version_;
    ++reorders_;
    return {};
}

void instance_set::reserve(std::size_t instances) {
    if (instances > capacity_ && instances <= std::size_t(1) << 31) {
        settle_all();
        if (status s = grow(std::uint32_t(instances)); !s)
            log(log_level::warning, s.err().code, "instance_set: reserve: " + s.err().message);
    }
    slot_of_.reserve(instances);
}

void instance_set::clear() {
    for (std::uint32_t slot : slot_of_) {
        dense_of_[slot] = no_index;
        generation_[slot] = next_generation(generation_[slot]);
        free_slots_.push_back(slot);
    }
    size_ = 0;
    fresh_.fill(0xff);  // nothing to bring up to date
    slot_of_.clear();
    for (auto& levels : levels_->by_pass)
        if (levels) levels->clear();
    ++version_;
    ++reorders_;
}

std::uint32_t instance_set::level_color(std::uint32_t level) {
    // Distinct, saturated, and exact in RGBA8: red, green, blue, yellow, magenta, cyan, white, orange.
    static constexpr std::uint32_t colors[max_lod_levels] = {0xff0000ffu, 0xff00ff00u, 0xffff0000u, 0xff00ffffu,
                                                             0xffff00ffu, 0xffffff00u, 0xffffffffu, 0xff0080ffu};
    return colors[level % max_lod_levels];
}

std::span<std::uint8_t> instance_set::levels_of_pass(std::uint8_t pass) const {
    std::lock_guard lock(levels_->mutex);
    auto& by_pass = levels_->by_pass;
    if (by_pass.size() <= pass) by_pass.resize(std::size_t(pass) + 1);
    if (!by_pass[pass]) by_pass[pass] = std::make_unique<std::vector<std::uint8_t>>(size(), no_level);
    return *by_pass[pass];
}

}  // namespace pace
