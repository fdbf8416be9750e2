// Records the draw-level commands of a stream (viewport, scissor, binds, draws, debug labels)
// into one command buffer, keeping what it has bound. The frame's walker uses one for the
// commands of a pass it records itself; workers use one per draw range, each with its own
// secondary command buffer, counts and errors, so ranges are recorded side by side and merged
// in order afterwards. It reads the device's handle pools and never changes them.
#pragma once

#include <optional>
#include <vector>

#include "pace/stream/indirect.hpp"
#include "vk_device.hpp"

namespace pace::vk {

struct vk_recorder {
    vk_device& dev;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    vk_target* target = nullptr;
    VkViewport viewport{};
    VkRect2D scissor{};
    vk_pipeline_object* pipeline = nullptr;
    bool pipeline_bound = false;
    const vk_buffer* index_buffer = nullptr;
    // Counted here, added to the device's counters by whoever owns the recorder.
    std::uint64_t commands = 0, draws = 0, pipeline_binds = 0, descriptor_binds = 0, indirect_draws = 0;
    std::vector<error> errors;

    // A pass (or range) starts with nothing bound.
    void reset(vk_target* t) {
        target = t;
        pipeline = nullptr;
        pipeline_bound = false;
        index_buffer = nullptr;
    }
    void fail(error e) { errors.push_back(std::move(e)); }

    void set_viewport(const VkViewport& v) {
        viewport = v;
        vkCmdSetViewport(cmd, 0, 1, &viewport);
    }
    void set_scissor(const VkRect2D& r) {
        scissor = r;
        vkCmdSetScissor(cmd, 0, 1, &scissor);
    }
    void full_scissor() { set_scissor({{0, 0}, {target->width, target->height}}); }

    // Records from now on into `secondary`, a fresh secondary of the open pass: it inherits no
    // state, so the pass's viewport, scissor and constants (once set) are set again there and
    // nothing else is bound.
    void start(VkCommandBuffer secondary, const VkViewport& v, const VkRect2D& r, std::optional<std::uint32_t> pass_offset) {
        cmd = secondary;
        reset(target);
        set_viewport(v);
        set_scissor(r);
        if (pass_offset) {
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, dev.layouts.pipeline_layout, 0, 1, &dev.layouts.pass_set, 1,
                                    &*pass_offset);
            ++descriptor_binds;
        }
    }

    // The draw-level commands, one member each (the walker, vk_execute.cpp, handles the rest).
    // Streams arrive checked by the validating layer; the guards here only keep a missing object
    // from being dereferenced.
    const command_stream* stream = nullptr;  // where labels live

    void execute(const set_viewport_cmd& c) { set_viewport({float(c.x), float(c.y), float(c.width), float(c.height), 0, 1}); }
    void execute(const set_scissor_cmd& c) {
        if (!target) return;
        if (!c.enabled) full_scissor();
        else set_scissor({{c.x, c.y}, {std::uint32_t(c.width), std::uint32_t(c.height)}});
    }
    void execute(const bind_pipeline_cmd& c) {
        const std::size_t* index = dev.pipes.handles.get(c.pipeline);
        pipeline = index && target ? &dev.pipes.objects[*index] : nullptr;
        pipeline_bound = false;
        if (!pipeline) return;
        auto v = dev.variant(*pipeline, dev.attachments_of(*target));
        if (!v) {  // building the pipeline for this target failed: the device's own error
            fail(v.err());
            pipeline = nullptr;
            return;
        }
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, *v);
        ++pipeline_binds;
        pipeline_bound = true;
    }
    void execute(const bind_vertex_buffer_cmd& c) {
        if (const vk_buffer* b = dev.pools.buffers.get(c.buffer)) {
            const VkDeviceSize offset = dev.ring_base(*b) + c.offset;
            vkCmdBindVertexBuffers(cmd, c.stream, 1, &b->buffer, &offset);
        }
    }
    void execute(const bind_index_buffer_cmd& c) {
        if ((index_buffer = dev.pools.buffers.get(c.buffer)))
            vkCmdBindIndexBuffer(cmd, index_buffer->buffer, dev.ring_base(*index_buffer) + c.offset,
                                 c.format == std::uint32_t(index_type::u16) ? VK_INDEX_TYPE_UINT16 : VK_INDEX_TYPE_UINT32);
    }
    void execute(const bind_instances_cmd& c) {
        if (const vk_buffer* b = dev.pools.buffers.get(c.buffer)) {
            const VkDeviceSize offset = dev.ring_base(*b) + c.offset;
            vkCmdBindVertexBuffers(cmd, instance_binding, 1, &b->buffer, &offset);
        }
    }
    void execute(const bind_parameters_cmd& c) {
        const vk_parameters* p = dev.pools.parameters.get(c.parameters);
        if (!p) return;
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, dev.layouts.pipeline_layout, 1, 1, &p->set, 0, nullptr);
        ++descriptor_binds;
    }
    void execute(const draw_indexed_cmd& c) {
        if (!target || !pipeline_bound || !index_buffer) return;
        vkCmdDrawIndexed(cmd, c.index_count, c.instance_count, c.first_index, c.base_vertex, c.first_instance);
        ++draws;
    }
    void execute(const bind_storage_cmd& c) { push_storage(c, VK_PIPELINE_BIND_POINT_GRAPHICS); }
    bool gpu_work(const char* what) {
        if (dev.ctx.gpu_work) return true;
        fail(make_error(log_code::unsupported, std::string(what) + ": the application's device was made without what GPU "
                                                                 "work needs (application_vulkan::gpu_work)"));
        return false;
    }
    void execute(const draw_indexed_indirect_cmd& c) {
        const vk_buffer* b = dev.pools.buffers.get(c.buffer);
        if (!target || !pipeline_bound || !index_buffer || !b || !gpu_work("draw_indexed_indirect")) return;
        vkCmdDrawIndexedIndirect(cmd, b->buffer, c.offset, c.draw_count, c.stride ? c.stride : sizeof(draw_indexed_arguments));
        draws += c.draw_count;
        ++indirect_draws;
    }
    void execute(const draw_indexed_indirect_count_cmd& c) {
        const vk_buffer* b = dev.pools.buffers.get(c.buffer);
        const vk_buffer* n = dev.pools.buffers.get(c.count_buffer);
        if (!target || !pipeline_bound || !index_buffer || !b || !n || !gpu_work("draw_indexed_indirect_count")) return;
        vkCmdDrawIndexedIndirectCount(cmd, b->buffer, c.offset, n->buffer, c.count_offset, c.max_draws,
                                      c.stride ? c.stride : sizeof(draw_indexed_arguments));
        ++indirect_draws;
    }
    // A storage buffer into set 2 at `point`, pushed (VK_KHR_push_descriptor): the walker pushes
    // the compute scope's, a pass's recorder its draws'.
    void push_storage(const bind_storage_cmd& c, VkPipelineBindPoint point) {
        const vk_buffer* b = dev.pools.buffers.get(c.buffer);
        if (!b) return;
        if (!dev.ctx.push_descriptors) {
            fail(make_error(log_code::unsupported, "bind_storage: the application's device was made without what GPU work "
                                                   "needs (application_vulkan::gpu_work)"));
            return;
        }
        const VkDescriptorBufferInfo info{b->buffer, dev.ring_base(*b) + c.offset, c.size ? c.size : VK_WHOLE_SIZE};
        VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        write.dstBinding = c.slot;
        write.descriptorCount = 1;
        write.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        write.pBufferInfo = &info;
        dev.ctx.push_descriptors(cmd, point, dev.layouts.pipeline_layout, 2, 1, &write);
        ++descriptor_binds;
    }
    void execute(const debug_group_begin_cmd& c) {
        if (!dev.ctx.begin_label) return;
        const std::string name(stream->text(c.label));
        const VkDebugUtilsLabelEXT l{VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT, nullptr, name.c_str(), {0, 0, 0, 0}};
        dev.ctx.begin_label(cmd, &l);
    }
    void execute(const debug_group_end_cmd&) {
        if (dev.ctx.end_label) dev.ctx.end_label(cmd);
    }
    // A range's own start: its secondary is begun by whoever records it.
    void execute(const begin_range_cmd&) {}
};

template <class C>
concept recordable = requires(vk_recorder& r, const C& c) { r.execute(c); };
// The recorder records every command a draw range may hold (command_list.inc's scope column).
#define PACE_RECORDS_IN_RANGES(name, scope) \
    static_assert(!in_ranges(command_scope::scope) || recordable<name##_cmd>, #name " may lie in a draw range: vk_recorder records it");
PACE_COMMAND_LIST(PACE_RECORDS_IN_RANGES)
#undef PACE_RECORDS_IN_RANGES

}  // namespace pace::vk
