// First-fit sub-allocation of large GL buffers (the thesis's opengl_memory_manager): meshes and
// parameter blocks share a few big buffers, so creating one is cheap and buffer binds are rare.
#pragma once

#include <cstdint>
#include <vector>

#include "pace/gl/gl_api.hpp"
#include "pace/base/first_fit.hpp"

namespace pace::gl {

struct gl_allocation {
    GLuint buffer = 0;
    std::uint64_t offset = 0;
    std::uint64_t size = 0;
};

class gl_memory_manager {
public:
    static constexpr std::uint64_t block_size = 16u << 20;

    gl_memory_manager(const gl_api& gl, std::uint64_t alignment) : gl_(gl), alignment_(alignment) {}
    ~gl_memory_manager();

    // First free range that fits; a new block (at least block_size) when none does.
    gl_allocation allocate(std::uint64_t size);
    void free(const gl_allocation& a);

    std::size_t block_count() const { return blocks_.size(); }
    std::uint64_t bytes_in_use() const { return in_use_; }

private:
    struct block {
        GLuint buffer;
        first_fit ranges;
    };

    const gl_api& gl_;
    std::uint64_t alignment_;
    std::vector<block> blocks_;
    std::uint64_t in_use_ = 0;
};

}  // namespace pace::gl
