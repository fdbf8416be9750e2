#include "gl_memory_manager.hpp"

#include <algorithm>

namespace pace::gl {

gl_memory_manager::~gl_memory_manager() {
    for (block& b : blocks_) gl_.DeleteBuffers(1, &b.buffer);
}

gl_allocation gl_memory_manager::allocate(std::uint64_t size) {
    const std::uint64_t need = (std::max<std::uint64_t>(size, 1) + alignment_ - 1) / alignment_ * alignment_;
    for (block& b : blocks_)
        if (auto at = b.ranges.allocate(need, alignment_)) {
            in_use_ += need;
            return {b.buffer, *at, need};
        }
    block b{0, first_fit(std::max(block_size, need))};
    gl_.CreateBuffers(1, &b.buffer);
    // Dynamic storage: contents are uploaded with glNamedBufferSubData as objects are created.
    gl_.NamedBufferStorage(b.buffer, GLsizeiptr(b.ranges.size()), nullptr, GL_DYNAMIC_STORAGE_BIT);
    const std::string label = "pace.pool." + std::to_string(blocks_.size());
    gl_.ObjectLabel(GL_BUFFER, b.buffer, GLsizei(label.size()), label.c_str());
    const std::uint64_t at = *b.ranges.allocate(need, alignment_);
    blocks_.push_back(std::move(b));
    in_use_ += need;
    return {blocks_.back().buffer, at, need};
}

void gl_memory_manager::free(const gl_allocation& a) {
    auto b = std::find_if(blocks_.begin(), blocks_.end(), [&](const block& x) { return x.buffer == a.buffer; });
    if (b == blocks_.end() || a.size == 0) return;
    b->ranges.free(a.offset, a.size);
    in_use_ -= a.size;
}

}  // namespace pace::gl
