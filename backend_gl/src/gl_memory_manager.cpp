#include "gl_memory_manager.hpp"

#include <algorithm>

namespace pace::gl {

gl_memory_manager::~gl_memory_manager() {
    for (block& b : blocks_) gl_.DeleteBuffers(1, &b.buffer);
}

gl_allocation gl_memory_manager::allocate(std::uint64_t size) {
    const std::uint64_t need = (std::max<std::uint64_t>(size, 1) + alignment_ - 1) / alignment_ * alignment_;
    for (block& b : blocks_) {
        for (std::size_t i = 0; i < b.free.size(); ++i) {
            range& r = b.free[i];
            if (r.size < need) continue;
            const gl_allocation a{b.buffer, r.offset, need};
            r.offset += need;
            r.size -= need;
            if (r.size == 0) b.free.erase(b.free.begin() + std::ptrdiff_t(i));
            in_use_ += need;
            return a;
        }
    }
    block b{0, std::max(block_size, need), {}};
    gl_.CreateBuffers(1, &b.buffer);
    // Dynamic storage: contents are uploaded with glNamedBufferSubData as objects are created.
    gl_.NamedBufferStorage(b.buffer, GLsizeiptr(b.size), nullptr, GL_DYNAMIC_STORAGE_BIT);
    const std::string label = "pace.pool." + std::to_string(blocks_.size());
    gl_.ObjectLabel(GL_BUFFER, b.buffer, GLsizei(label.size()), label.c_str());
    if (b.size > need) b.free.push_back({need, b.size - need});
    blocks_.push_back(std::move(b));
    in_use_ += need;
    return {blocks_.back().buffer, 0, need};
}

void gl_memory_manager::free(const gl_allocation& a) {
    auto b = std::find_if(blocks_.begin(), blocks_.end(), [&](const block& x) { return x.buffer == a.buffer; });
    if (b == blocks_.end() || a.size == 0) return;
    auto& f = b->free;
    auto it = std::lower_bound(f.begin(), f.end(), a.offset, [](const range& r, std::uint64_t o) { return r.offset < o; });
    it = f.insert(it, {a.offset, a.size});
    // Merge with the next and previous free ranges.
    if (it + 1 != f.end() && it->offset + it->size == (it + 1)->offset) {
        it->size += (it + 1)->size;
        f.erase(it + 1);
    }
    if (it != f.begin() && (it - 1)->offset + (it - 1)->size == it->offset) {
        (it - 1)->size += it->size;
        f.erase(it);
    }
    in_use_ -= a.size;
}

}  // namespace pace::gl
