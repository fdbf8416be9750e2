// Records the draw-level commands of a stream (viewport, scissor, binds, draws, debug labels)
// into one command buffer, keeping what it has bound. The frame's walker uses one for the
// commands of a pass it records itself; workers use one per draw range, each with its own
// secondary command buffer, counts and errors, so ranges are recorded side by side and merged
// in order afterwards. It reads the device's handle pools and never changes them.
#pragma once

#include <optional>
#include <vector>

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
    std::uint64_t commands = 0, draws = 0, pipeline_binds = 0, descriptor_binds = 0;
    std::vector<error> errors;

    // A pass (or range) starts with nothing bound.
    void reset(vk_target* t) {
        target = t;
        pipeline = nullptr;
        pipeline_bound = false;
        index_buffer = nullptr;
    }
    void fail(error e) { errors.push_back(std::move(e)); }

    const vk_buffer* buffer_of(buffer_handle h, const char* where) {
        const vk_buffer* b = dev.buffers_.get(h);
        if (!b)
            fail(make_error(dev.buffers_.state(h) == handle_state::stale ? log_code::stale_handle : log_code::invalid_handle,
                            std::string(where) + ": buffer handle " + std::to_string(h.index) + ":" +
                                std::to_string(h.generation) + " is not live"));
        return b;
    }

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
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, dev.pipeline_layout_, 0, 1, &dev.pass_set_, 1,
                                    &*pass_offset);
            ++descriptor_binds;
        }
    }

    // Records c if it is a draw-level command; false for the commands the walker handles.
    template <class C>
    bool record([[maybe_unused]] const command_stream& stream, const C& c) {
        if constexpr (std::is_same_v<C, set_viewport_cmd>) {
            set_viewport({float(c.x), float(c.y), float(c.width), float(c.height), 0, 1});
        } else if constexpr (std::is_same_v<C, set_scissor_cmd>) {
            if (!target) return true;
            if (!c.enabled) full_scissor();
            else set_scissor({{c.x, c.y}, {std::uint32_t(c.width), std::uint32_t(c.height)}});
        } else if constexpr (std::is_same_v<C, bind_pipeline_cmd>) {
            const std::size_t* index = dev.pipelines_.get(c.pipeline);
            if (!index || !target) {
                fail(make_error(log_code::stale_handle, "bind_pipeline: pipeline handle is not live, or no pass"));
                pipeline = nullptr;
                return true;
            }
            pipeline = &dev.pipeline_objects_[*index];
            auto v = dev.variant(*pipeline, vk_device::color_format(*target), vk_device::has_depth(*target));
            if (!v) {
                fail(v.err());
                pipeline = nullptr;
                return true;
            }
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, *v);
            ++pipeline_binds;
            pipeline_bound = true;
        } else if constexpr (std::is_same_v<C, bind_vertex_buffer_cmd>) {
            if (c.stream >= vertex_format::max_streams) {
                fail(make_error(log_code::out_of_range, "bind_vertex_buffer: stream " + std::to_string(c.stream)));
                return true;
            }
            if (const vk_buffer* b = buffer_of(c.buffer, "bind_vertex_buffer")) {
                const VkDeviceSize offset = dev.ring_base(*b) + c.offset;
                vkCmdBindVertexBuffers(cmd, c.stream, 1, &b->buffer, &offset);
            }
        } else if constexpr (std::is_same_v<C, bind_index_buffer_cmd>) {
            if ((index_buffer = buffer_of(c.buffer, "bind_index_buffer")))
                vkCmdBindIndexBuffer(cmd, index_buffer->buffer, dev.ring_base(*index_buffer) + c.offset,
                                     c.format == std::uint32_t(index_type::u16) ? VK_INDEX_TYPE_UINT16 : VK_INDEX_TYPE_UINT32);
        } else if constexpr (std::is_same_v<C, bind_instances_cmd>) {
            if (const vk_buffer* b = buffer_of(c.buffer, "bind_instances")) {
                const VkDeviceSize offset = dev.ring_base(*b) + c.offset;
                vkCmdBindVertexBuffers(cmd, instance_binding, 1, &b->buffer, &offset);
            }
        } else if constexpr (std::is_same_v<C, bind_parameters_cmd>) {
            const vk_parameters* p = dev.parameters_.get(c.parameters);
            if (!p) {
                fail(make_error(log_code::stale_handle, "bind_parameters: parameter block handle is not live"));
                return true;
            }
            for (const texture_binding& t : p->textures)
                if (!dev.textures_.get(t.texture)) fail(make_error(log_code::stale_handle, "bind_parameters: a texture of the block is gone"));
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, dev.pipeline_layout_, 1, 1, &p->set, 0, nullptr);
            ++descriptor_binds;
        } else if constexpr (std::is_same_v<C, draw_indexed_cmd>) {
            if (!target || !pipeline_bound || !pipeline || !index_buffer) {
                fail(make_error(log_code::invalid_argument, "draw_indexed outside a pass or without pipeline and index buffer"));
                return true;
            }
            vkCmdDrawIndexed(cmd, c.index_count, c.instance_count, c.first_index, c.base_vertex, c.first_instance);
            ++draws;
        } else if constexpr (std::is_same_v<C, debug_group_begin_cmd>) {
            const std::string name(stream.text(c.label));
            if (dev.begin_label_) {
                const VkDebugUtilsLabelEXT l{VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT, nullptr, name.c_str(), {0, 0, 0, 0}};
                dev.begin_label_(cmd, &l);
            }
        } else if constexpr (std::is_same_v<C, debug_group_end_cmd>) {
            if (dev.end_label_) dev.end_label_(cmd);
        } else {
            return false;
        }
        return true;
    }
};

}  // namespace pace::vk
