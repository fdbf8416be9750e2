#include "pace/device/vertex_format.hpp"

#include <algorithm>

namespace pace {

std::uint32_t size_of(vertex_type type) {
    switch (type) {
        case vertex_type::float2: return 8;
        case vertex_type::float3: return 12;
        case vertex_type::float4: return 16;
        case vertex_type::unorm8x4: return 4;
        case vertex_type::uint16x4: return 8;
        case vertex_type::uint1: return 4;
    }
    return 0;
}

std::uint32_t size_of(index_type type) { return type == index_type::u16 ? 2u : 4u; }

vertex_format vertex_format::interleaved(std::initializer_list<std::pair<vertex_semantic, vertex_type>> attrs) {
    vertex_format f;
    std::uint32_t offset = 0;
    for (const auto& [semantic, type] : attrs) {
        f.attributes.push_back({semantic, type, offset, 0});
        offset += size_of(type);
    }
    f.strides[0] = offset;
    return f;
}

vertex_format vertex_format::with_only(std::initializer_list<vertex_semantic> keep) const {
    vertex_format f;
    f.strides = strides;
    for (const vertex_attribute& a : attributes)
        if (std::find(keep.begin(), keep.end(), a.semantic) != keep.end()) f.attributes.push_back(a);
    return f;
}

const vertex_attribute* vertex_format::find(vertex_semantic semantic) const {
    auto it = std::find_if(attributes.begin(), attributes.end(),
                           [&](const vertex_attribute& a) { return a.semantic == semantic; });
    return it == attributes.end() ? nullptr : &*it;
}

std::uint32_t vertex_format::stream_count() const {
    std::uint32_t n = 0;
    for (const vertex_attribute& a : attributes) n = std::max(n, a.stream + 1);
    return n;
}

std::string_view to_string(vertex_semantic semantic) {
    switch (semantic) {
        case vertex_semantic::position: return "position";
        case vertex_semantic::normal: return "normal";
        case vertex_semantic::uv: return "uv";
        case vertex_semantic::color: return "color";
        case vertex_semantic::joints: return "joints";
        case vertex_semantic::weights: return "weights";
        case vertex_semantic::tangent: return "tangent";
    }
    return "unknown";
}

status check_vertex_format(const vertex_format& format, std::string_view pipeline) {
    for (const vertex_attribute& a : format.attributes) {
        const std::string what = "pipeline '" + std::string(pipeline) + "': attribute " + std::string(to_string(a.semantic));
        if (a.stream >= vertex_format::max_streams || format.strides[a.stream] == 0)
            return make_error(log_code::invalid_argument, what + " has no stream stride");
        if (std::uint64_t(a.offset) + size_of(a.type) > format.strides[a.stream])
            return make_error(log_code::invalid_argument, what + " at byte " + std::to_string(a.offset) + " (" +
                                                              std::to_string(size_of(a.type)) + " bytes) runs past its stream's stride of " +
                                                              std::to_string(format.strides[a.stream]));
    }
    return {};
}

}  // namespace pace
