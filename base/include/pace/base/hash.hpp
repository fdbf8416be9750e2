/// \file
/// FNV-1a, 64 bit: small, stable across runs and platforms; used for stream and pipeline keys.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace pace {

inline constexpr std::uint64_t fnv_offset = 0xcbf29ce484222325ull;  ///< FNV-1a's offset basis (64 bits).
inline constexpr std::uint64_t fnv_prime = 0x100000001b3ull;  ///< FNV-1a's prime (64 bits).

/// FNV-1a of `bytes`, continuing from `h`.
inline std::uint64_t fnv1a(std::span<const std::byte> bytes, std::uint64_t h = fnv_offset) {
    for (std::byte b : bytes) {
        h ^= static_cast<std::uint64_t>(b);
        h *= fnv_prime;
    }
    return h;
}

/// FNV-1a of a trivially copyable value's bytes, continuing from `h`.
template <class T>
std::uint64_t fnv1a_value(const T& value, std::uint64_t h) {
    return fnv1a(std::as_bytes(std::span<const T, 1>(&value, 1)), h);
}

}  // namespace pace
