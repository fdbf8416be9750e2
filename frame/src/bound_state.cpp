#include "bound_state.hpp"

#include <algorithm>

namespace pace {

std::uint32_t bound_state::bind(command_stream& s, const material_pass& mp, const mesh& m) {
    std::uint32_t skipped = 0;
    if (mp.pipeline != pipeline) {
        s.bind_pipeline({.pipeline = mp.pipeline});
        pipeline = mp.pipeline;
    } else {
        ++skipped;
    }
    const std::uint32_t streams = std::max<std::uint32_t>(m.format.stream_count(), 1);
    for (std::uint32_t v = 0; v < streams; ++v) {
        if (m.vertex_buffers[v] != vertex_buffers[v] || m.vertex_offsets[v] != vertex_offsets[v]) {
            s.bind_vertex_buffer({.stream = v, .buffer = m.vertex_buffers[v], .offset = m.vertex_offsets[v]});
            vertex_buffers[v] = m.vertex_buffers[v];
            vertex_offsets[v] = m.vertex_offsets[v];
        } else {
            ++skipped;
        }
    }
    if (m.index_buffer != index_buffer || m.index_offset != index_offset) {
        s.bind_index_buffer({.buffer = m.index_buffer, .offset = m.index_offset, .format = static_cast<std::uint32_t>(m.index_type)});
        index_buffer = m.index_buffer;
        index_offset = m.index_offset;
    } else {
        ++skipped;
    }
    if (mp.parameters != parameters) {
        s.bind_parameters({.parameters = mp.parameters});
        parameters = mp.parameters;
    } else {
        ++skipped;
    }
    return skipped;
}

}  // namespace pace
