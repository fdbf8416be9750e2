// Recording a command stream into the frame's command buffer and submitting it. Three frames
// are in flight: recording frame N waits only for frame N-3's fence.
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstring>
#include <optional>

#include "pace/base/parallel.hpp"
#include "pace/device/pass_constants.hpp"
#include "vk_barriers.hpp"
#include "vk_device.hpp"
#include "vk_recorder.hpp"

namespace pace::vk {

VkFormat vk_device::color_format(texture_format f) {
    return f == texture_format::srgb8_alpha8 ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM;
}

vk_attachments vk_device::attachments_of(const vk_target& t) {
    vk_attachments a{color_format(t), VK_FORMAT_UNDEFINED, VkSampleCountFlagBits(t.desc.samples)};
    if (const vk_image* d = t.depth.valid() ? pools.textures.get(t.depth) : nullptr) a.depth = d->format;
    if (t.ms_depth.image) a.depth = t.ms_depth.format;
    return a;
}

VkCommandBuffer vk_device::next_secondary(vk_worker& w, const vk_attachments& a) {
    if (w.used == w.secondaries.size()) {
        VkCommandBuffer sec = VK_NULL_HANDLE;
        const VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO, nullptr, w.pool,
                                                VK_COMMAND_BUFFER_LEVEL_SECONDARY, 1};
        frame_check(vkAllocateCommandBuffers(ctx.device, &alloc, &sec), "vkAllocateCommandBuffers");
        w.secondaries.push_back(sec);
    }
    const VkCommandBuffer sec = w.secondaries[w.used++];
    VkCommandBufferInheritanceRenderingInfo rendering{VK_STRUCTURE_TYPE_COMMAND_BUFFER_INHERITANCE_RENDERING_INFO};
    rendering.colorAttachmentCount = a.color == VK_FORMAT_UNDEFINED ? 0 : 1;
    rendering.pColorAttachmentFormats = &a.color;
    rendering.depthAttachmentFormat = a.depth;
    rendering.rasterizationSamples = a.samples;
    const VkCommandBufferInheritanceInfo inheritance{VK_STRUCTURE_TYPE_COMMAND_BUFFER_INHERITANCE_INFO, &rendering};
    const VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO, nullptr,
                                         VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT |
                                             VK_COMMAND_BUFFER_USAGE_RENDER_PASS_CONTINUE_BIT,
                                         &inheritance};
    frame_check(vkBeginCommandBuffer(sec, &begin), "vkBeginCommandBuffer");
    return sec;
}

std::vector<vk_recorder> vk_device::record_ranges(const command_stream& stream, vk_frame& f,
                                                  std::span<const std::pair<std::size_t, std::size_t>> spans,
                                                  const vk_recorder& pass, std::optional<std::uint32_t> pass_offset,
                                                  VkCommandBuffer primary) {
    const std::size_t n = spans.size();
    // Worker w records ranges w, w + workers, ... into secondaries from its own pool (a pool is
    // used by one thread at a time); the primary executes them in range order.
    const std::size_t workers = std::min({n, std::size_t(max_recording_workers),
                                          std::size_t(std::max(1, tbb::this_task_arena::max_concurrency()))});
    std::vector<vk_recorder> recs(n, vk_recorder{*this});
    const vk_attachments attachments = attachments_of(*pass.target);
    parallel_for(std::size_t(0), workers, [&](std::size_t w) {
        for (std::size_t r = w; r < n; r += workers) {
            vk_recorder& rec = recs[r];
            rec.target = pass.target;
            rec.start(next_secondary(f.workers[w], attachments), pass.viewport, pass.scissor, pass_offset);
            rec.stream = &stream;
            dispatch(stream, spans[r].first, spans[r].second, [&](const auto& c) {
                ++rec.commands;
                // The validating layer admits only commands of the in-range scopes into a range.
                if constexpr (in_ranges(std::remove_cvref_t<decltype(c)>::scope)) rec.execute(c);
            });
            frame_check(vkEndCommandBuffer(rec.cmd), "vkEndCommandBuffer");
        }
    });
    std::vector<VkCommandBuffer> cmds;
    for (const vk_recorder& rec : recs) cmds.push_back(rec.cmd);
    vkCmdExecuteCommands(primary, std::uint32_t(n), cmds.data());
    stats.vk.command_buffers += n;
    return recs;
}

void vk_device::read_timers(vk_frame& f) {
    if (!ctx.timestamps || f.timed.empty()) return;
    std::vector<std::uint64_t> ticks(f.queries_used);
    if (vkGetQueryPoolResults(ctx.device, f.queries, 0, f.queries_used, ticks.size() * 8, ticks.data(), 8,
                              VK_QUERY_RESULT_64_BIT) != VK_SUCCESS)
        return;  // not ready: keep the previous figures rather than wait
    frames.latest_times.clear();
    for (auto& [name, q] : f.timed)
        frames.latest_times.push_back({name, double(ticks[q[1]] - ticks[q[0]]) * double(ctx.gpu_props.limits.timestampPeriod) * 1e-6});
}

void vk_device::frame_check(VkResult r, const char* call) {
    if (r == VK_SUCCESS) return;
    std::lock_guard lock(frames.failure_lock);
    // Named as the submit's failure is: execute's fail() adds the "vk: ".
    if (!frames.failure) frames.failure = make_error(vk_check(r, call).err().code, std::string(call) + ": " + result_name(r));
}

void vk_device::begin_frame() {
    frames.slot = std::uint32_t(frames.index % frames_in_flight);
    vk_frame& f = frames.slots[frames.slot];
    if (f.submitted) {
        profiler::zone wait(profiler_, stage::present);
        frame_check(vkWaitForFences(ctx.device, 1, &f.fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
        frame_check(vkResetFences(ctx.device, 1, &f.fence), "vkResetFences");
        read_timers(f);
        f.submitted = false;
    }
    for (vk_buffer& r : f.retired_staging) free_buffer(r);
    f.retired_staging.clear();
    frames.recording = {};
    if (window_) {
        profiler::zone acquire(profiler_, stage::present);
        frames.recording.presenting = window_->acquire(ctx.gpu, ctx.device, frames.acquired[frames.slot], frames.recording.image);
    }
    frame_check(vkResetCommandPool(ctx.device, f.pool, 0), "vkResetCommandPool");
    for (vk_worker& w : f.workers) {
        frame_check(vkResetCommandPool(ctx.device, w.pool, 0), "vkResetCommandPool");
        w.used = 0;
    }
    f.timed.clear();
    f.queries_used = 0;
    f.staging_used = 0;

    frames.recording.open = true;
    frames.recording.errors_before = stats.backend.errors;
    frames.recording.primary = frames.recording.cmd = f.cmd;
    const VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO, nullptr,
                                         VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT, nullptr};
    frame_check(vkBeginCommandBuffer(f.cmd, &begin), "vkBeginCommandBuffer");
    ++stats.vk.command_buffers;
    if (ctx.timestamps) vkCmdResetQueryPool(f.cmd, f.queries, 0, max_timestamps);
}

status vk_device::execute_part(const command_stream& part) {
    if (!frames.recording.open) begin_frame();
    return run(part);
}

// The frame's walker: one member per command (command_stream.hpp's command_executor). Pass-level
// commands are recorded here; draw-level ones go to the pass's recorder, and each run of draw
// ranges to the workers (record_ranges), whose commands the walker then skips. The stream
// arrives checked by the validating layer.
struct vk_executor {
    vk_device& d;
    const command_stream& stream;
    vk_frame& f = d.frames.slots[d.frames.slot];
    vk_recorder& rec = *d.frames.pass_recorder;
    vk_frames::frame_recording& fr = d.frames.recording;  // carries over from part to part
    const VkCommandBuffer primary = fr.primary;
    VkCommandBuffer& cmd = fr.cmd;  // where pass-level commands go: the primary, or the pass's own secondary
    status first;

    // Where each draw range of this part starts and ends in its command arena, and how many
    // commands it holds (a range runs to the next begin_range, the end of its pass or the end
    // of the part).
    struct range_span {
        std::size_t begin, end, commands;
    };
    std::vector<range_span> ranges;
    std::size_t next_range = 0;
    std::size_t skip = 0;  // commands of ranges the workers recorded

    void fail(error e) {
        ++d.stats.backend.errors;
        log(log_level::error, e.code, "vk: " + e.message);
        if (first.ok()) first = std::move(e);
    }
    void find_ranges() {
        const std::span<const std::byte> arena = stream.command_arena();
        bool open = false;
        for (std::size_t at = 0; at < arena.size();) {
            command_stream::header h;
            std::memcpy(&h, arena.data() + at, sizeof h);
            if (open && (h.type == command_type::begin_range || h.type == command_type::end_pass)) ranges.back().end = at;
            if (h.type == command_type::begin_range) ranges.push_back({at, arena.size(), 0});
            open = h.type == command_type::begin_range || (open && h.type != command_type::end_pass);
            if (open) ++ranges.back().commands;
            at += h.size;
        }
    }
    std::uint32_t timestamp(VkPipelineStageFlags2 stage) {
        if (!d.ctx.timestamps || f.queries_used >= max_timestamps) return 0;
        vkCmdWriteTimestamp2(cmd, stage, f.queries, f.queries_used);
        return f.queries_used++;
    }
    void drain(vk_recorder& r) {
        d.stats.backend.commands += r.commands;
        d.stats.backend.draws += r.draws;
        d.stats.vk.pipeline_binds += r.pipeline_binds;
        d.stats.vk.descriptor_binds += r.descriptor_binds;
        d.stats.vk.indirect_draws += r.indirect_draws;
        r.commands = r.draws = r.pipeline_binds = r.descriptor_binds = r.indirect_draws = 0;
        for (error& e : r.errors) fail(std::move(e));
        r.errors.clear();
    }
    VkCommandBuffer begin_secondary(vk_worker& w) {
        VkCommandBuffer sec = d.next_secondary(w, d.attachments_of(*rec.target));
        ++d.stats.vk.command_buffers;
        return sec;
    }
    void end_secondary() {
        d.frame_check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
        vkCmdExecuteCommands(primary, 1, &cmd);
        cmd = primary;
    }
    // A draw-level command: into the pass's secondary (a new one after the pass's ranges, with
    // the pass's state), through the recorder.
    template <class C>
    void draw_level(const C& c) {
        if (fr.in_pass && cmd == primary) {
            cmd = begin_secondary(f.workers[0]);
            rec.start(cmd, rec.viewport, rec.scissor, fr.pass_offset);
        }
        rec.cmd = cmd;
        rec.stream = &stream;
        rec.execute(c);
        drain(rec);
    }

    void execute(const begin_pass_cmd& c) {
        vk_target* target = d.target_of(c.target);
        if (!target) target = &d.pools.default_target;
        fr.target_color = target->color.valid() ? d.pools.textures.get(target->color) : nullptr;
        vk_image* target_depth = target->depth.valid() ? d.pools.textures.get(target->depth) : nullptr;
        // A multisampled target draws into its sample images and resolves into its colour.
        const bool multisampled = target->ms_color.image != VK_NULL_HANDLE;
        vk_image* draw_color = multisampled ? &target->ms_color : fr.target_color;
        if (multisampled) target_depth = target->ms_depth.image ? &target->ms_depth : nullptr;
        fr.in_pass = true;
        fr.pass_offset.reset();
        const std::string name(stream.text(c.label));
        if (d.ctx.begin_label) {
            const VkDebugUtilsLabelEXT l{VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT, nullptr, name.c_str(), {0, 0, 0, 0}};
            d.ctx.begin_label(cmd, &l);
        }
        const std::uint32_t q0 = timestamp(VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT);
        if (d.ctx.timestamps) f.timed.push_back({name, {q0, q0}});
        if (fr.target_color) d.transition(cmd, *fr.target_color, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
        if (multisampled) d.transition(cmd, *draw_color, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
        if (target_depth) d.transition(cmd, *target_depth, target_depth->attachment_layout());
        VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        color.imageView = draw_color ? draw_color->view : VK_NULL_HANDLE;
        color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        if (multisampled) {
            color.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
            color.resolveImageView = fr.target_color->view;
            color.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        }
        color.loadOp = (c.clear_flags & clear_color_bit) ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
        color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        std::memcpy(color.clearValue.color.float32, glm::value_ptr(c.clear_color), 16);
        VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        depth.imageView = target_depth ? target_depth->view : VK_NULL_HANDLE;
        depth.imageLayout = target_depth ? target_depth->attachment_layout() : VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
        depth.loadOp = (c.clear_flags & clear_depth_bit) ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
        depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        depth.clearValue.depthStencil = {c.clear_depth, 0};
        VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
        info.renderArea = {{0, 0}, {target->width, target->height}};
        info.layerCount = 1;
        info.colorAttachmentCount = fr.target_color ? 1 : 0;
        info.pColorAttachments = &color;
        info.pDepthAttachment = target_depth ? &depth : nullptr;
        info.flags = VK_RENDERING_CONTENTS_SECONDARY_COMMAND_BUFFERS_BIT;
        vkCmdBeginRendering(cmd, &info);
        // The pass's own commands go into a secondary of worker 0; a secondary starts with no
        // state, so it sets its viewport and scissor.
        rec.target = target;
        cmd = begin_secondary(f.workers[0]);
        rec.start(cmd, {0, 0, float(target->width), float(target->height), 0, 1}, {{0, 0}, {target->width, target->height}},
                  std::nullopt);
    }
    void execute(const end_pass_cmd&) {
        if (!fr.in_pass) return;
        if (cmd != primary) end_secondary();
        vkCmdEndRendering(cmd);
        if (d.ctx.timestamps && !f.timed.empty()) f.timed.back().second[1] = timestamp(VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT);
        // Render targets end ready to be sampled by later passes; the frame stays an attachment.
        if (rec.target != &d.pools.default_target) {
            if (fr.target_color) d.transition(cmd, *fr.target_color, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
            vk_image* dp = rec.target->depth.valid() ? d.pools.textures.get(rec.target->depth) : nullptr;
            if (dp && !rec.target->ms_color.image) d.transition(cmd, *dp, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        }
        if (d.ctx.end_label) d.ctx.end_label(cmd);
        fr.in_pass = false;
        rec.target = nullptr;
    }
    void execute(const begin_range_cmd&) {
        if (!fr.in_pass) return;
        // This and the pass's following ranges in this part: one secondary each, recorded by
        // workers; the walker skips their commands.
        if (cmd != primary) end_secondary();
        std::size_t last = next_range;
        while (last + 1 < ranges.size() && ranges[last].end == ranges[last + 1].begin) ++last;
        std::vector<std::pair<std::size_t, std::size_t>> spans;
        for (std::size_t r = next_range; r <= last; ++r) {
            spans.push_back({ranges[r].begin, ranges[r].end});
            skip += ranges[r].commands;
        }
        --skip;                  // this begin_range is the current command
        --d.stats.backend.commands;  // and its worker counts it
        for (vk_recorder& r : d.record_ranges(stream, f, spans, rec, fr.pass_offset, primary)) drain(r);
        next_range = last + 1;
    }
    void execute(const set_pass_constants_cmd& c) {
        const VkDeviceSize align = std::max<VkDeviceSize>(d.ctx.gpu_props.limits.minUniformBufferOffsetAlignment, 16);
        const VkDeviceSize slot = (fr.pass_used + align - 1) / align * align;
        // The ring's capacity is this backend's own limit: passes past it in one frame are reported.
        if (slot + c.data.size > vk_layouts::pass_slot_size) {
            fail(make_error(log_code::out_of_range, "set_pass_constants: more passes in one frame than the " +
                                                        std::to_string(vk_layouts::pass_slot_size) + "-byte ring holds"));
            return;
        }
        const VkDeviceSize at = VkDeviceSize(d.frames.slot) * vk_layouts::pass_slot_size + slot;
        std::memcpy(d.layouts.pass_ring.memory.mapped + at, stream.data(c.data).data(), c.data.size);
        fr.pass_used = slot + c.data.size;
        fr.pass_offset = std::uint32_t(at);
        ++d.stats.vk.descriptor_binds;
        // Outside a pass, for the compute work that follows (a pass sets its own).
        vkCmdBindDescriptorSets(cmd, fr.in_pass ? VK_PIPELINE_BIND_POINT_GRAPHICS : VK_PIPELINE_BIND_POINT_COMPUTE,
                                d.layouts.pipeline_layout, 0, 1, &d.layouts.pass_set, 1, &*fr.pass_offset);
    }
    void execute(const update_buffer_cmd& c) {
        const vk_buffer* b = d.pools.buffers.get(c.buffer);
        if (!b) return;
        const auto bytes = stream.data(c.data);
        if (b->ring) {
            std::memcpy(b->memory.mapped + d.ring_base(*b) + c.offset, bytes.data(), bytes.size());
            return;
        }
        // Through the frame's staging buffer, ordered before everything after it.
        const auto from = stage(bytes);
        if (!from) return;
        const VkBufferCopy region{*from, c.offset, bytes.size()};
        vkCmdCopyBuffer(cmd, f.staging.buffer, b->buffer, 1, &region);
        VkMemoryBarrier2 mb{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
        mb.srcStageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
        mb.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        // What reads an uploaded buffer (vertices, indices, constants, storage, indirect records)
        // and the next upload.
        mb.dstStageMask = VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT | VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT |
                          VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT |
                          VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT |
                          VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
        mb.dstAccessMask = VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_INDEX_READ_BIT | VK_ACCESS_2_UNIFORM_READ_BIT |
                           VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT |
                           VK_ACCESS_2_TRANSFER_WRITE_BIT;
        const VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO, nullptr, 0, 1, &mb, 0, nullptr, 0, nullptr};
        vkCmdPipelineBarrier2(cmd, &dep);
    }
    // Copies bytes into the frame's staging buffer: where they are in it, or nothing (reported).
    std::optional<VkDeviceSize> stage(std::span<const std::byte> bytes) {
        if (f.staging_used + bytes.size() > f.staging.size) {
            // A bigger one; the old one holds this frame's earlier uploads, which the open
            // command buffer still copies from, so it is retired, not freed.
            auto s = d.make_buffer("pace.frame_staging", std::max<VkDeviceSize>(1 << 20, (f.staging.size + bytes.size()) * 2),
                                   VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                   VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
            if (!s) {
                fail(s.err());
                return std::nullopt;
            }
            if (f.staging.buffer) f.retired_staging.push_back(f.staging);
            f.staging = *s;
            f.staging_used = 0;
        }
        const VkDeviceSize at = f.staging_used;
        std::memcpy(f.staging.memory.mapped + at, bytes.data(), bytes.size());
        f.staging_used += (bytes.size() + 15) / 16 * 16;
        return at;
    }
    void memory_barrier(VkPipelineStageFlags2 src_stages, VkAccessFlags2 src, VkPipelineStageFlags2 dst_stages, VkAccessFlags2 dst) {
        const VkMemoryBarrier2 mb{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2, nullptr, src_stages, src, dst_stages, dst};
        const VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO, nullptr, 0, 1, &mb, 0, nullptr, 0, nullptr};
        vkCmdPipelineBarrier2(cmd, &dep);
    }
    static constexpr VkPipelineStageFlags2 shader_stages =
        VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
    // The block's uniform buffer is copied into in the stream's order: after the shaders before
    // it read the old constants (frames still in flight included), before those after it read.
    void execute(const update_parameters_cmd& c) {
        const vk_parameters* p = d.pools.parameters.get(c.parameters);
        if (!p) return;
        const auto from = stage(stream.data(c.data));
        if (!from) return;
        memory_barrier(shader_stages, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
        const VkBufferCopy region{*from, 0, c.data.size};
        vkCmdCopyBuffer(cmd, f.staging.buffer, p->ubo, 1, &region);
        memory_barrier(VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, shader_stages,
                       VK_ACCESS_2_UNIFORM_READ_BIT);
    }
    void execute(const update_texture_cmd& c) {
        vk_image* img = d.pools.textures.get(c.texture);
        if (!img) return;
        const auto from = stage(stream.data(c.data));
        if (!from) return;
        d.transition(cmd, *img, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
        const VkBufferImageCopy region{*from, 0, 0, {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1}, {std::int32_t(c.x), std::int32_t(c.y), 0},
                                       {c.width, c.height, 1}};
        vkCmdCopyBufferToImage(cmd, f.staging.buffer, img->image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
        d.transition(cmd, *img, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    }
    void execute(const timestamp_cmd& c) {
        if (fr.in_pass) return;  // timestamps inside dynamic rendering would split it; the pass has its own
        const std::uint32_t q = timestamp(VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT);
        if (d.ctx.timestamps) f.timed.push_back({"timestamp " + std::to_string(c.query), {q, q}});
    }
    // Draw-level commands (command_list.inc's in_pass and anywhere scopes) go through the pass's
    // recorder; the two bindings the compute scope uses too are bound here outside passes.
    template <class C>
        requires(in_ranges(C::scope))
    void execute(const C& c) {
        draw_level(c);
    }
    void execute(const bind_parameters_cmd& c) {
        if (fr.in_pass) return draw_level(c);
        if (const vk_parameters* p = d.pools.parameters.get(c.parameters)) {  // for the compute work that follows
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, d.layouts.pipeline_layout, 1, 1, &p->set, 0, nullptr);
            ++d.stats.vk.descriptor_binds;
        }
    }
    void execute(const bind_storage_cmd& c) {
        if (fr.in_pass) return draw_level(c);
        rec.cmd = cmd;
        rec.push_storage(c, VK_PIPELINE_BIND_POINT_COMPUTE);
        drain(rec);
    }
    void execute(const bind_compute_pipeline_cmd& c) {
        const std::size_t* index = d.pipes.handles.get(c.pipeline);
        if (!index || !d.pipes.objects[*index].compute) return;
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, d.pipes.objects[*index].compute);
        ++d.stats.vk.pipeline_binds;
    }
    void execute(const dispatch_cmd& c) {
        vkCmdDispatch(cmd, c.x, c.y, c.z);
        ++d.stats.vk.dispatches;
    }
    void execute(const dispatch_indirect_cmd& c) {
        if (const vk_buffer* b = d.pools.buffers.get(c.buffer)) {
            vkCmdDispatchIndirect(cmd, b->buffer, c.offset);
            ++d.stats.vk.dispatches;
        }
    }
    void execute(const barrier_cmd& c) {
        const layout_use before = use_of_access(c.before), after = use_of_access(c.after);
        VkMemoryBarrier2 mb{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
        mb.srcStageMask = before.stages;
        mb.srcAccessMask = before.writes;
        mb.dstStageMask = after.stages;
        mb.dstAccessMask = after.reads | after.writes;
        const VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO, nullptr, 0, 1, &mb, 0, nullptr, 0, nullptr};
        vkCmdPipelineBarrier2(cmd, &dep);
    }
    void execute(const copy_buffer_cmd& c) {
        const vk_buffer* from = d.pools.buffers.get(c.source);
        const vk_buffer* to = d.pools.buffers.get(c.destination);
        if (!from || !to) return;
        const VkBufferCopy region{d.ring_base(*from) + c.source_offset, c.destination_offset, c.size};
        vkCmdCopyBuffer(cmd, from->buffer, to->buffer, 1, &region);
    }
    void execute(const copy_depth_cmd& c) {
        vk_target* target = c.target.valid() ? d.target_of(c.target) : &d.pools.default_target;
        vk_image* depth = target && target->depth.valid() ? d.pools.textures.get(target->depth) : nullptr;
        const vk_buffer* b = d.pools.buffers.get(c.buffer);
        if (!depth || !b || depth->format != VK_FORMAT_D32_SFLOAT) return;
        // The copy waits for the pass's depth writes (the layout's barrier); the image goes back
        // to the layout it was in, for the passes that draw into or sample it next.
        const VkImageLayout back = depth->layout;
        d.transition(cmd, *depth, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
        const VkBufferImageCopy region{c.offset, 0, 0, {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1}, {0, 0, 0},
                                       {target->width, target->height, 1}};
        vkCmdCopyImageToBuffer(cmd, depth->image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, b->buffer, 1, &region);
        if (back != VK_IMAGE_LAYOUT_UNDEFINED) d.transition(cmd, *depth, back);
    }
    void execute(const fill_buffer_cmd& c) {
        if (const vk_buffer* b = d.pools.buffers.get(c.buffer))
            vkCmdFillBuffer(cmd, b->buffer, c.offset, c.size ? c.size : VK_WHOLE_SIZE, c.value);
    }
};
static_assert(command_executor<vk_executor>, "the walker handles every command of command_list.inc");

status vk_device::run(const command_stream& stream) {
    vk_executor e{*this, stream};
    e.find_ranges();
    dispatch(stream, [&](const auto& c) {
        if (e.skip) {
            --e.skip;  // recorded and counted by the range's worker
            return;
        }
        ++stats.backend.commands;
        e.execute(c);
    });
    return e.first;
}

status vk_device::execute(const command_stream& stream) {
    status first = execute_part(stream);
    vk_frame& f = frames.slots[frames.slot];
    VkCommandBuffer& cmd = frames.recording.cmd;
    const bool presenting = frames.recording.presenting;
    const std::uint32_t image = frames.recording.image;
    auto fail = [&](error e) {
        ++stats.backend.errors;
        log(log_level::error, e.code, "vk: " + e.message);
        if (first.ok()) first = std::move(e);
    };
    if (frames.recording.in_pass) {
        if (cmd != frames.recording.primary) {
            frame_check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
            vkCmdExecuteCommands(frames.recording.primary, 1, &cmd);
            cmd = frames.recording.primary;
        }
        vkCmdEndRendering(cmd);  // unvalidated streams only: the validating layer ends the pass itself
    }
    if (presenting) window_->record_blit(cmd, *pools.textures.get(pools.default_target.color), image);
    frame_check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
    const VkCommandBufferSubmitInfo cb{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO, nullptr, cmd, 0};
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cb;
    VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    if (presenting) {
        wait.semaphore = frames.acquired[frames.slot];
        wait.stageMask = VK_PIPELINE_STAGE_2_BLIT_BIT;  // the acquired image is first written by the blit
        signal.semaphore = window_->ready_semaphore(image);
        signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
        submit.waitSemaphoreInfoCount = 1;
        submit.pWaitSemaphoreInfos = &wait;
        submit.signalSemaphoreInfoCount = 1;
        submit.pSignalSemaphoreInfos = &signal;
    }
    ++stats.vk.submissions;
    if (std::optional<error> failed = std::exchange(frames.failure, std::nullopt)) {
        fail(std::move(*failed));  // a command buffer that did not record is not submitted
    } else {
        profiler::zone submitting(profiler_, stage::submit);
        if (VkResult r = vkQueueSubmit2(ctx.queue, 1, &submit, f.fence); r != VK_SUCCESS)
            fail(make_error(log_code::backend_message, "vkQueueSubmit2: " + result_name(r)));
        else
            f.submitted = true;
    }
    if (presenting && f.submitted) {
        profiler::zone present(profiler_, stage::present);
        window_->present(ctx.gpu, ctx.device, ctx.queue, image);
    }
    ++frames.index;
    ++stats.backend.frames;
    const std::uint64_t errors_before = frames.recording.errors_before;
    frames.recording = {};
    if (first.ok() && stats.backend.errors != errors_before)
        first = make_error(log_code::backend_message, "Vulkan reported " + std::to_string(stats.backend.errors - errors_before) +
                                                          " error(s) this frame (see log)");
    return first;
}

}  // namespace pace::vk
