#include "device_instance_memory.hpp"

#include <algorithm>

namespace pace {

device_instance_memory::~device_instance_memory() {
    // Each set back into its own memory (it copies its latest state out of the mapped block).
    while (!sets_.empty()) {
        instance_set* set = sets_.back();
        if (status s = set->place(nullptr, 0); !s) sets_.pop_back();  // cannot fail but by allocation
    }
    (void)backend_.finish();
    for (auto& [block, h] : blocks_) (void)backend_.destroy(h);
    for (auto& [frame, h] : released_) (void)backend_.destroy(h);
}

status device_instance_memory::place(instance_set& set, std::uint64_t frame) {
    if (set.placed() && std::find(sets_.begin(), sets_.end(), &set) == sets_.end())
        return make_error(log_code::invalid_argument, "place_on_device: the set is placed in another renderer's memory");
    const bool here = set.placed();
    if (status s = set.place(this, std::uint32_t(frame % regions_)); !s) return s;
    if (!here) sets_.push_back(&set);
    return {};
}

void device_instance_memory::next_frame(std::uint64_t frame) {
    frame_ = frame;
    for (instance_set* set : sets_) set->select_region(std::uint32_t(frame % regions_));
    // A block released in frame F was named by frame F's stream at the latest, which has executed:
    // the backend keeps a destroyed buffer until the frames in flight that use it are done.
    std::erase_if(released_, [&](const std::pair<std::uint64_t, buffer_handle>& r) {
        if (r.first >= frame) return false;
        (void)backend_.destroy(r.second);
        return true;
    });
}

std::optional<buffer_handle> device_instance_memory::buffer_of(const std::byte* block) const {
    const auto b = blocks_.find(block);
    if (b == blocks_.end()) return std::nullopt;
    return b->second;
}

result<std::byte*> device_instance_memory::allocate(std::size_t bytes) {
    auto b = backend_.create_buffer({.name = "pace.instance_set.state",
                                     .kind = buffer_kind::storage,
                                     .usage = buffer_usage::mapped,
                                     .size = bytes});
    if (!b) return b.err();
    auto memory = backend_.map_buffer(*b);
    if (!memory) {
        (void)backend_.destroy(*b);
        return memory.err();
    }
    blocks_[memory->data()] = *b;
    return memory->data();
}

void device_instance_memory::release(std::byte* block) {
    const auto b = blocks_.find(block);
    if (b == blocks_.end()) return;
    released_.push_back({frame_, b->second});
    blocks_.erase(b);
}

void device_instance_memory::moved(const instance_set* from, instance_set* to) {
    std::erase(sets_, from);
    if (to) sets_.push_back(to);
}

}  // namespace pace
