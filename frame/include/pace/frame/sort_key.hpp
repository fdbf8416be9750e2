/// \file
/// The 64-bit render-job sort key. Sorting ascending by key gives the draw order of a frame:
/// 
///   bit  63      56 55 54            39 38            24 23                     0
///       +----------+--+----------------+----------------+-----------------------+
///       | pass  8  |T0| material  16   | geometry 15    | depth 24, near -> far |  opaque
///       +----------+--+----------------+---+------------+--+--------------------+
///       | pass  8  |T1| depth 24, far -> near   | material  16  | reserved 15     |  translucent
///       +----------+--+-------------------------+---------------+-----------------+
/// 
/// Passes run in order; within a pass every opaque job precedes every translucent one (T bit).
/// Opaque jobs group by material (fewest state changes), then by geometry (what is drawn: the
/// mesh's handle index and the submesh, geometry_of; the jobs of one submesh stay together, so a
/// mesh's LOD levels, which share materials, and the submeshes of an instance drawn with one
/// material each form one instanced batch instead of interleaving by depth), then front to back
/// (least overdraw); translucent jobs go back to front (correct blending), material only
/// breaking depth ties.
/// Equal keys keep submission order (list, then transform, then the transform's jobs in order):
/// the render queue sorts each visible transform's depth over its submission index.
#pragma once

#include <algorithm>
#include <cstdint>

namespace pace::sort_key {

inline constexpr int pass_shift = 56;  ///< bit of the pass index
inline constexpr int translucent_shift = 55;  ///< bit of the translucent flag
inline constexpr int opaque_material_shift = 39;  ///< bit of an opaque key's material
inline constexpr int opaque_geometry_shift = 24;  ///< bit of an opaque key's geometry
inline constexpr int opaque_depth_shift = 0;  ///< bit of an opaque key's depth
inline constexpr int translucent_depth_shift = 31;  ///< bit of a translucent key's depth (inverted: far first)
inline constexpr int translucent_material_shift = 15;  ///< bit of a translucent key's material

inline constexpr std::uint64_t pass_mask = 0xffu;  ///< the pass index's bits
inline constexpr std::uint64_t material_mask = 0xffffu;  ///< the material's bits
inline constexpr std::uint64_t geometry_mask = 0x7fffu;  ///< the geometry's bits
inline constexpr std::uint64_t depth_mask = 0xffffffu;  ///< the depth's bits
inline constexpr std::uint32_t max_depth = 0xffffffu;  ///< The largest quantized depth.

/// Depth in [0, 1] (distance / far plane) to the 24-bit field; out-of-range values clamp.
constexpr std::uint32_t quantize_depth(float depth01) {
    /// In double: 0xffffff + 0.5 is not representable in float and would round up to 2^24,
    /// which the 24-bit mask would wrap to 0 (the farthest job sorting as the nearest).
    const double d = std::clamp(double(depth01), 0.0, 1.0);
    return static_cast<std::uint32_t>(d * double(max_depth) + 0.5);
}

/// The geometry field of a submesh: mesh index * 8 + submesh, low 15 bits (4096 meshes of up to
/// 8 submeshes apart; past that two geometries may share a value, which only splits batches).
constexpr std::uint32_t geometry_of(std::uint32_t mesh_index, std::uint32_t submesh) {
    return (mesh_index * 8u + submesh) & 0x7fffu;
}

/// `geometry`: geometry_of the job's submesh (low 15 bits kept); translucent keys leave it out.
constexpr std::uint64_t encode(std::uint8_t pass, bool translucent, std::uint16_t material,
                               std::uint32_t depth24, std::uint32_t geometry = 0) {
    const std::uint64_t p = std::uint64_t(pass) << pass_shift;
    const std::uint64_t m = std::uint64_t(material);
    const std::uint64_t d = std::uint64_t(depth24) & depth_mask;
    if (!translucent)
        return p | (m << opaque_material_shift) | ((geometry & geometry_mask) << opaque_geometry_shift) |
               (d << opaque_depth_shift);
    return p | (std::uint64_t(1) << translucent_shift) |
           ((depth_mask - d) << translucent_depth_shift) | (m << translucent_material_shift);
}

/// A sort key taken apart into its fields.
struct decoded {
    std::uint8_t pass{};  ///< the pass index
    bool translucent{};  ///< whether the job is translucent
    std::uint16_t material{};  ///< the material's sort id
    std::uint32_t depth24{};   ///< as given to encode (un-inverted for translucent keys)
    std::uint32_t geometry{};  ///< opaque keys; 0 for translucent ones
};

/// The fields of `key`.
constexpr decoded decode(std::uint64_t key) {
    decoded out{};
    out.pass = static_cast<std::uint8_t>((key >> pass_shift) & pass_mask);
    out.translucent = ((key >> translucent_shift) & 1u) != 0;
    if (!out.translucent) {
        out.material = static_cast<std::uint16_t>((key >> opaque_material_shift) & material_mask);
        out.depth24 = static_cast<std::uint32_t>((key >> opaque_depth_shift) & depth_mask);
        out.geometry = static_cast<std::uint32_t>((key >> opaque_geometry_shift) & geometry_mask);
    } else {
        out.material = static_cast<std::uint16_t>((key >> translucent_material_shift) & material_mask);
        out.depth24 = static_cast<std::uint32_t>(depth_mask - ((key >> translucent_depth_shift) & depth_mask));
    }
    return out;
}

}  // namespace pace::sort_key
