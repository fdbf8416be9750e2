/// \file
/// Parameter blocks: a material's constants and textures, created once and bound by handle.
#pragma once

#include <cstddef>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "pace/base/resource_handles.hpp"
#include "pace/base/result.hpp"
#include "pace/device/texture.hpp"

namespace pace {

/// A texture bound at a sampler slot of a parameter block.
struct texture_binding {
    texture_handle texture{};  ///< the texture bound
    sampler_desc sampler{};  ///< how it is sampled
};

/// A parameter block to create: the material block's constants and its textures.
struct parameter_block_desc {
    static constexpr std::size_t max_constants = 256;  ///< bytes; one std140 uniform block
    static constexpr std::size_t max_textures = 8;  ///< sampler slots, at most

    std::string name{};  ///< debug label
    std::vector<std::byte> constants{};  ///< the material block's bytes (std140)
    std::vector<texture_binding> textures{};  ///< by sampler slot

    /// The constants from a trivially copyable struct laid out as the program's block.
    template <class T>
    void set_constants(const T& value) {
        static_assert(std::is_trivially_copyable_v<T> && sizeof(T) <= max_constants);
        constants.resize(sizeof(T));
        std::memcpy(constants.data(), &value, sizeof(T));
    }
};

/// The limits every backend enforces on a parameter block (texture liveness is the backend's).
inline status check_limits(const parameter_block_desc& d) {
    if (d.constants.size() > parameter_block_desc::max_constants)
        return make_error(log_code::invalid_argument, "parameter block '" + d.name + "': constants over 256 bytes");
    if (d.textures.size() > parameter_block_desc::max_textures)
        return make_error(log_code::invalid_argument, "parameter block '" + d.name + "': more than 8 textures");
    return {};
}

}  // namespace pace
