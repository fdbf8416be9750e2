#include "pace/base/first_fit.hpp"

#include <algorithm>

namespace pace {

std::optional<std::uint64_t> first_fit::allocate(std::uint64_t size, std::uint64_t alignment) {
    for (std::size_t i = 0; i < free_.size(); ++i) {
        const range r = free_[i];
        const std::uint64_t start = (r.offset + alignment - 1) / alignment * alignment;
        if (start + size > r.offset + r.size) continue;
        const range before{r.offset, start - r.offset};
        const range after{start + size, r.offset + r.size - start - size};
        free_.erase(free_.begin() + std::ptrdiff_t(i));
        if (after.size) free_.insert(free_.begin() + std::ptrdiff_t(i), after);
        if (before.size) free_.insert(free_.begin() + std::ptrdiff_t(i), before);
        return start;
    }
    return std::nullopt;
}

void first_fit::free(std::uint64_t offset, std::uint64_t size) {
    if (size == 0) return;
    auto it = std::lower_bound(free_.begin(), free_.end(), offset, [](const range& r, std::uint64_t o) { return r.offset < o; });
    it = free_.insert(it, {offset, size});
    if (it + 1 != free_.end() && it->offset + it->size == (it + 1)->offset) {
        it->size += (it + 1)->size;
        free_.erase(it + 1);
    }
    if (it != free_.begin() && (it - 1)->offset + (it - 1)->size == it->offset) {
        (it - 1)->size += it->size;
        free_.erase(it);
    }
}

std::uint64_t first_fit::free_bytes() const {
    std::uint64_t n = 0;
    for (const range& r : free_) n += r.size;
    return n;
}

}  // namespace pace
