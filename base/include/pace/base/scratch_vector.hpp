/// \file
/// A vector whose resize() leaves new elements of a trivial type uninitialized: for working
/// arrays filled whole after they are sized each frame, where value-initializing them (a memset
/// of every new element) would write each byte once more for nothing.
#pragma once

#include <memory>
#include <utility>
#include <vector>

namespace pace {

/// std::allocator, but constructing without arguments default-initializes (no zeroing).
template <class T>
struct default_init_allocator : std::allocator<T> {
    using value_type = T;
    template <class U>
    struct rebind {
        using other = default_init_allocator<U>;
    };
    default_init_allocator() = default;
    template <class U>
    default_init_allocator(const default_init_allocator<U>&) noexcept {}
    template <class U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
        ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        std::construct_at(p, std::forward<Args>(args)...);
    }
};

/// A std::vector of working values that resize() does not zero.
template <class T>
using scratch_vector = std::vector<T, default_init_allocator<T>>;

}  // namespace pace
