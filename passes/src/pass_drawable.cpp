#include "pace/passes/pass_drawable.hpp"

#include <cstring>
#include <vector>

#include "pace/device/instance_record.hpp"
#include "pace/device/pass_constants.hpp"

namespace pace {

result<pass_drawable> pass_drawable::create(backend& b, const desc& d) {
    pass_drawable out(b);
    auto pipeline = b.create_pipeline(d.pipeline);
    if (!pipeline) return pipeline.err();
    out.pipeline_ = *pipeline;
    auto vb = b.create_buffer(d.vertices);
    if (!vb) return vb.err();
    out.vertices_ = *vb;
    auto ib = b.create_buffer(d.indices);
    if (!ib) return ib.err();
    out.indices_ = *ib;
    if (d.parameters) {
        auto block = b.create_parameter_block(*d.parameters);
        if (!block) return block.err();
        out.parameters_ = *block;
    }
    return out;
}

pass_drawable::pass_drawable(pass_drawable&& other) noexcept
    : backend_(other.backend_), pipeline_(other.pipeline_), vertices_(other.vertices_), indices_(other.indices_),
      parameters_(other.parameters_) {
    other.pipeline_ = {};
    other.vertices_ = other.indices_ = {};
    other.parameters_ = {};
}

pass_drawable::~pass_drawable() {
    if (parameters_.valid()) (void)backend_->destroy(parameters_);
    if (indices_.valid()) (void)backend_->destroy(indices_);
    if (vertices_.valid()) (void)backend_->destroy(vertices_);
    if (pipeline_.valid()) (void)backend_->destroy(pipeline_);
}

void pass_drawable::draw(command_stream& s, const frame_context& ctx, std::uint32_t index_count,
                         std::uint32_t instance_count) const {
    s.bind_pipeline({.pipeline = pipeline_});
    s.bind_vertex_buffer({.stream = 0, .buffer = vertices_, .offset = 0});
    s.bind_index_buffer({.buffer = indices_, .offset = 0, .format = std::uint32_t(index_type::u32)});
    if (parameters_.valid()) s.bind_parameters({.parameters = parameters_});
    s.bind_instances({.buffer = ctx.instance_buffer, .offset = ctx.instance_base});
    s.draw_indexed({.index_count = index_count, .first_index = 0, .base_vertex = 0, .instance_count = instance_count,
                    .first_instance = ctx.first_instance});
}

void write_instances(command_stream& s, const frame_context& ctx, std::span<const glm::mat4> transforms) {
    std::vector<instance_record> records;
    records.reserve(transforms.size());
    for (const glm::mat4& t : transforms) records.push_back(make_instance_record(t));
    const std::span<const std::byte> bytes = std::as_bytes(std::span(records));
    const std::size_t at = std::size_t(ctx.first_instance) * instance_stride;
    if (!ctx.instance_memory.empty()) {
        if (at <= ctx.instance_memory.size() && bytes.size() <= ctx.instance_memory.size() - at)
            std::memcpy(ctx.instance_memory.data() + at, bytes.data(), bytes.size());
        return;
    }
    s.update_buffer({.buffer = ctx.instance_buffer, .offset = ctx.instance_base + at, .data = s.add_data(bytes)});
}

void set_pass_camera(command_stream& s, const camera& cam, glm::vec4 viewport, float time) {
    const pass_constants constants{cam.view(), cam.projection(), cam.view_projection(), glm::vec4(cam.position(), 1.0f),
                                   viewport, glm::vec4(time, 0.0f, 0.0f, 0.0f)};
    s.set_pass_constants({.data = s.add_data(std::as_bytes(std::span(&constants, 1)))});
}

}  // namespace pace
