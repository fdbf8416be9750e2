// A .glb put together from its JSON text and BIN chunk, for tests that break one part of it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace pace::test {

// The header (declaring `version`), the JSON chunk padded with spaces, and the BIN chunk, its
// declared length `bin_extra` bytes more than it holds.
inline std::vector<std::byte> glb_bytes(std::string json, std::span<const std::byte> bin, std::uint32_t version = 2,
                                        std::int64_t bin_extra = 0) {
    while (json.size() % 4) json += ' ';
    std::vector<std::byte> out;
    auto put = [&](std::uint32_t v) {
        const auto* p = reinterpret_cast<const std::byte*>(&v);
        out.insert(out.end(), p, p + 4);
    };
    put(0x46546c67u), put(version), put(std::uint32_t(12 + 8 + json.size() + 8 + bin.size()));
    put(std::uint32_t(json.size())), put(0x4e4f534au);
    for (char c : json) out.push_back(std::byte(c));
    put(std::uint32_t(std::int64_t(bin.size()) + bin_extra)), put(0x004e4942u);
    out.insert(out.end(), bin.begin(), bin.end());
    return out;
}

// `v`'s bytes appended to `out` (a BIN chunk put together by hand).
template <class T>
void append_bytes(std::vector<unsigned char>& out, const std::vector<T>& v) {
    const auto* p = reinterpret_cast<const unsigned char*>(v.data());
    out.insert(out.end(), p, p + v.size() * sizeof(T));
}

}  // namespace pace::test
