// The OBJ targets' inputs: the bytes up to the first NUL are the OBJ, the rest its MTL.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <utility>

inline std::pair<std::string_view, std::string_view> split_at_nul(const std::uint8_t* data, std::size_t size) {
    const std::string_view all(reinterpret_cast<const char*>(data), size);
    const std::size_t nul = all.find('\0');
    return {all.substr(0, nul), nul == std::string_view::npos ? std::string_view{} : all.substr(nul + 1)};
}
