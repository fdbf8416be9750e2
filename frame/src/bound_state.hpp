// What an encoder has bound in the stream it records: the binds a draw of a mesh with a material
// pass needs, leaving out those that change nothing. Shared by the render queue's draws and GPU
// culling's indirect ones, so both bind alike.
#pragma once

#include <array>
#include <cstdint>

#include "pace/stream/command_stream.hpp"
#include "pace/frame/material.hpp"
#include "pace/frame/mesh.hpp"

namespace pace {

struct bound_state {
    pipeline_handle pipeline;
    parameter_block_handle parameters;
    std::array<buffer_handle, vertex_format::max_streams> vertex_buffers{};
    std::array<std::uint64_t, vertex_format::max_streams> vertex_offsets{};
    buffer_handle index_buffer;
    std::uint64_t index_offset = 0;

    // Records the binds of a draw of `m` with `mp`; returns how many were left out.
    std::uint32_t bind(command_stream& s, const material_pass& mp, const mesh& m);
};

}  // namespace pace
