// Instance sets placed in device memory (renderer::place_on_device): each set's block is a
// persistently mapped storage buffer the application writes and GPU culling reads in place, with
// one region per frame the device may still read (frame_latency() + 1, at least the renderer's
// instance regions). The renderer selects every set's region for each frame; a block a set grew
// out of is destroyed once the frames that read it are done. When the memory goes (the renderer
// does), every set moves back into its own.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "pace/device/backend.hpp"
#include "pace/frame/instance_set.hpp"

namespace pace {

class device_instance_memory final : public instance_memory {
public:
    device_instance_memory(backend& b, std::uint32_t regions) : backend_(b), regions_(regions) {}
    ~device_instance_memory() override;
    device_instance_memory(const device_instance_memory&) = delete;
    device_instance_memory& operator=(const device_instance_memory&) = delete;

    // Moves the set's state here, its region the one of `frame`; the backend's error if the buffer
    // cannot be made or mapped (the set stays where it was).
    status place(instance_set& set, std::uint64_t frame);
    // Frame `frame` is next: each set's region is frame % regions(); blocks released before the
    // frame before it are destroyed.
    void next_frame(std::uint64_t frame);
    // The buffer holding a placed set's block (instance_set::settled().block); none for a block
    // that is not here.
    std::optional<buffer_handle> buffer_of(const std::byte* block) const;

    std::uint32_t regions() const override { return regions_; }
    result<std::byte*> allocate(std::size_t bytes) override;
    void release(std::byte* block) override;
    void moved(const instance_set* from, instance_set* to) override;

private:
    backend& backend_;
    std::uint32_t regions_;
    std::uint64_t frame_ = 0;
    std::map<const std::byte*, buffer_handle> blocks_;
    std::vector<std::pair<std::uint64_t, buffer_handle>> released_;  // the frame it was released in
    std::vector<instance_set*> sets_;
};

}  // namespace pace
