#include "pace/instance_set.hpp"

#include <string>

#include "pace/scene_database.hpp"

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
        for (std::uint32_t v = 0; v < set.variant_count_; ++v) {
            const material_handle variant = v < model.variants.size() ? model.variants[v] : material_handle{};
            const material_handle level = l.materials.empty() ? material_handle{} : l.materials[std::min<std::size_t>(v, l.materials.size() - 1)];
            std::uint32_t g = job_groups::empty;
            for (std::uint32_t s = 0; s < m->submeshes.size(); ++s) {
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

instance_id instance_set::add(const instance_state& state) {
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
    dense_of_[slot] = size();
    slot_of_.push_back(slot);
    positions_.push_back(state.position);
    rotations_.push_back(state.rotation);
    scales_.push_back(state.scale);
    tints_.push_back(state.tint);
    variants_.push_back(state.variant < variant_count_ ? state.variant : 0);
    animations_.push_back(state.animation);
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
    auto at = index_of(id);
    if (!at) return at.err();
    const std::uint32_t i = *at, last = size() - 1;
    // The last instance moves into the gap: every array, and each pass's level.
    auto move_last = [&](auto& v) {
        v[i] = v[last];
        v.pop_back();
    };
    move_last(positions_);
    move_last(rotations_);
    move_last(scales_);
    move_last(tints_);
    move_last(variants_);
    move_last(animations_);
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
    positions_.reserve(instances);
    rotations_.reserve(instances);
    scales_.reserve(instances);
    tints_.reserve(instances);
    variants_.reserve(instances);
    animations_.reserve(instances);
    slot_of_.reserve(instances);
}

void instance_set::clear() {
    for (std::uint32_t slot : slot_of_) {
        dense_of_[slot] = no_index;
        generation_[slot] = next_generation(generation_[slot]);
        free_slots_.push_back(slot);
    }
    positions_.clear();
    rotations_.clear();
    scales_.clear();
    tints_.clear();
    variants_.clear();
    animations_.clear();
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
