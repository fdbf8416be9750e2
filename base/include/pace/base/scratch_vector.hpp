/// \file
/// A vector whose resize() leaves new elements of a trivial type uninitialized: for working
/// arrays filled whole after they are sized each frame, where value-initializing them (a memset
/// of every new element) would write each byte once more for nothing.
#pragma once

#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace pace {

/// std::allocator, but constructing without arguments default-initializes (no zeroing).
template <class T>
struct default_init_allocator : std::allocator<T> {
    using value_type = T;  ///< What it allocates.
    /// The same allocator for another type (what containers allocate their nodes with).
    template <class U>
    struct rebind {
        using other = default_init_allocator<U>;  ///< The allocator of U.
    };
    default_init_allocator() = default;
    /// Made from the allocator of another type (stateless: nothing to copy).
    template <class U>
    default_init_allocator(const default_init_allocator<U>&) noexcept {}
    /// Without arguments: default-initialized, so a trivial type is left as the memory holds it.
    template <class U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
        ::new (static_cast<void*>(p)) U;
    }
    /// With arguments: as std::allocator constructs.
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        std::construct_at(p, std::forward<Args>(args)...);
    }
};

/// A std::vector of working values that resize() does not zero.
template <class T>
using scratch_vector = std::vector<T, default_init_allocator<T>>;

}  // namespace pace
