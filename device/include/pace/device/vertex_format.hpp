/// \file
/// Vertex formats: attribute n of vertex i lives at i * stride(stream) + offset in its stream's
/// buffer. Several streams allow separate (non-interleaved) attribute arrays.
#pragma once

#include "pace/base/result.hpp"

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

namespace pace {

/// A skinned mesh's vertices carry four joint indices and their weights (linear blend skinning);
/// a normal-mapped one a tangent (xyz) and its bitangent's sign (w).
enum class vertex_semantic : std::uint8_t { position, normal, uv, color, joints, weights, tangent };
/// Every semantic, in enum order.
inline constexpr vertex_semantic all_vertex_semantics[] = {vertex_semantic::position, vertex_semantic::normal, vertex_semantic::uv,
                                                           vertex_semantic::color,    vertex_semantic::joints, vertex_semantic::weights,
                                                           vertex_semantic::tangent};
/// uint16x4 and uint1 are integer attributes (uvec4 and uint in GLSL), the others float.
enum class vertex_type : std::uint8_t { float2, float3, float4, unorm8x4, uint16x4, uint1 };

/// Whether a type is read as integers (uvec4, uint) rather than floats.
inline constexpr bool is_integer(vertex_type t) { return t == vertex_type::uint16x4 || t == vertex_type::uint1; }
/// The vertex shader's input location of a semantic (shaders/pace.glsl: PACE_POSITION...): 0 to
/// 3, then the instance record's locations, then joints 10, weights 11 and tangent 12.
inline constexpr std::uint32_t location_of(vertex_semantic s) {
    return s == vertex_semantic::joints ? 10u : s == vertex_semantic::weights ? 11u : s == vertex_semantic::tangent ? 12u : std::uint32_t(s);
}
/// The type of a mesh's indices.
enum class index_type : std::uint8_t { u16, u32 };

/// Bytes of one attribute of `type`.
std::uint32_t size_of(vertex_type type);
/// Bytes of one index of `type`.
std::uint32_t size_of(index_type type);
/// The semantic's name, as messages print it.
std::string_view to_string(vertex_semantic semantic);

/// One attribute of a vertex format: its semantic, type and offset.
struct vertex_attribute {
    vertex_semantic semantic = vertex_semantic::position;  ///< what it is
    vertex_type type = vertex_type::float3;  ///< how it is stored
    std::uint32_t offset = 0;  ///< bytes into its stream's vertex
    std::uint32_t stream = 0;  ///< which vertex buffer it is read from
    /// Same attribute.
    friend bool operator==(const vertex_attribute&, const vertex_attribute&) = default;
};

/// The attributes of a vertex stream and its stride.
struct vertex_format {
    static constexpr std::uint32_t max_streams = 4;  ///< Vertex buffers a format reads at most.

    std::vector<vertex_attribute> attributes{};  ///< every attribute read
    std::array<std::uint32_t, max_streams> strides{};  ///< bytes per vertex of each stream

    /// One interleaved stream, attributes packed in the order given.
    static vertex_format interleaved(std::initializer_list<std::pair<vertex_semantic, vertex_type>> attrs);

    /// The same streams and strides with only the attributes of `keep`: a pipeline that reads
    /// less of a mesh than its other pipelines (a depth-only pass wants the position alone).
    vertex_format with_only(std::initializer_list<vertex_semantic> keep) const;

    /// The attribute of `semantic`, or null.
    const vertex_attribute* find(vertex_semantic semantic) const;
    /// Streams used (1 + the highest attribute's stream; 0: none).
    std::uint32_t stream_count() const;
    /// Same attributes and strides.
    friend bool operator==(const vertex_format&, const vertex_format&) = default;
};

/// Every attribute inside its stream's vertex: a stream below max_streams with a stride, and
/// offset + size no more than that stride. Every backend checks a pipeline's format with it, so a
/// format one API would refuse is refused on all of them; errors name `pipeline`.
status check_vertex_format(const vertex_format& format, std::string_view pipeline);

}  // namespace pace
