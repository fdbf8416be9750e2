// Parameter blocks: a material's constants and textures, created once and bound by handle.
#pragma once

#include <cstddef>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "pace/resource_handles.hpp"
#include "pace/texture.hpp"

namespace pace {

struct texture_binding {
    texture_handle texture;
    sampler_desc sampler;
};

struct parameter_block_desc {
    static constexpr std::size_t max_constants = 256;  // bytes; one std140 uniform block

    std::string name;
    std::vector<std::byte> constants;
    std::vector<texture_binding> textures;

    template <class T>
    void set_constants(const T& value) {
        static_assert(std::is_trivially_copyable_v<T> && sizeof(T) <= max_constants);
        constants.resize(sizeof(T));
        std::memcpy(constants.data(), &value, sizeof(T));
    }
};

}  // namespace pace
