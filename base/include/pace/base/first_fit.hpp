/// \file
/// First-fit allocation of ranges in a block of a given size: the bookkeeping both GPU memory
/// managers (GL buffers, Vulkan device memory) share. Offsets only; the caller owns the memory.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace pace {

/// A first-fit allocator of ranges in a block of fixed size.
class first_fit {
public:
    /// A range of `size` bytes, all free.
    explicit first_fit(std::uint64_t size) : size_(size), free_{{0, size}} {}

    /// The lowest offset, aligned, where `size` bytes fit; nullopt when none does.
    std::optional<std::uint64_t> allocate(std::uint64_t size, std::uint64_t alignment);
    /// Returns a range given by allocate(); neighbouring free ranges merge.
    void free(std::uint64_t offset, std::uint64_t size);

    /// Bytes in all.
    std::uint64_t size() const { return size_; }
    /// Bytes free, in all ranges.
    std::uint64_t free_bytes() const;
    /// Free ranges (one when nothing is fragmented).
    std::size_t free_ranges() const { return free_.size(); }

private:
    struct range {
        std::uint64_t offset{}, size{};
    };
    std::uint64_t size_;
    std::vector<range> free_;  ///< sorted by offset, never adjacent
};

}  // namespace pace
