/// \file
/// Typed handles: a pool index plus a generation, as in sokol_gfx. A handle to a destroyed object
/// keeps its old generation, so using it is detected and reported instead of dereferenced.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace pace {

/// A typed handle: an index into a pool and the generation that was live when it was made.
template <class Tag>
struct handle {
    std::uint32_t index = 0;  ///< the slot
    std::uint32_t generation = 0;  ///< 0 = never valid

    /// Whether it names a slot at all (a default handle does not).
    bool valid() const { return generation != 0; }
    /// Same slot, same generation.
    friend bool operator==(handle, handle) = default;
};

/// What a handle names now: a live object, one since destroyed, or none.
enum class handle_state : std::uint8_t { live, stale, invalid };

/// A pool of T addressed by handle<Tag>. Freed slots are reused with a bumped generation.
template <class T, class Tag>
class handle_pool {
public:
    using handle_type = handle<Tag>;  ///< The handles it hands out.

    /// Stores `value` in a free slot and returns its handle.
    handle_type insert(T value) {
        std::uint32_t index;
        if (!free_.empty()) {
            index = free_.back();
            free_.pop_back();
        } else {
            index = static_cast<std::uint32_t>(slots_.size());
            slots_.push_back({});
        }
        slot& s = slots_[index];
        s.generation = s.generation + 1 == 0 ? 1 : s.generation + 1;  // skip 0 on wrap
        s.value = std::move(value);
        ++live_;
        return {index, s.generation};
    }

    /// Whether `h` names a live object, one since destroyed, or none.
    handle_state state(handle_type h) const {
        if (!h.valid() || h.index >= slots_.size()) return handle_state::invalid;
        const slot& s = slots_[h.index];
        return (s.value && s.generation == h.generation) ? handle_state::live : handle_state::stale;
    }

    /// The object `h` names, or null when it is not live.
    T* get(handle_type h) { return state(h) == handle_state::live ? &*slots_[h.index].value : nullptr; }
    /// The object `h` names, or null when it is not live.
    const T* get(handle_type h) const {
        return state(h) == handle_state::live ? &*slots_[h.index].value : nullptr;
    }

    /// Destroys the object `h` names; false when it was not live.
    bool erase(handle_type h) {
        if (state(h) != handle_state::live) return false;
        slots_[h.index].value.reset();
        free_.push_back(h.index);
        --live_;
        return true;
    }

    /// Live objects.
    std::size_t size() const { return live_; }

    /// Calls f(value) for every live object.
    template <class F>
    void for_each(F&& f) {
        for (std::uint32_t i = 0; i < slots_.size(); ++i)
            if (slots_[i].value) f(handle_type{i, slots_[i].generation}, *slots_[i].value);
    }

private:
    struct slot {
        std::uint32_t generation = 0;
        std::optional<T> value{};
    };
    std::vector<slot> slots_;
    std::vector<std::uint32_t> free_;
    std::size_t live_ = 0;
};

}  // namespace pace
