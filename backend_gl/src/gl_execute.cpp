// Executing a command stream on GL. A small state cache sits between the commands and GL, so
// a bind of what is already bound costs nothing; vertex buffer bindings are applied to the
// pipeline's vertex array at draw time, since pipelines of one vertex format share it.
#include <cstring>

#include "gl_device.hpp"
#include "pace/stream/barrier.hpp"
#include "pace/device/pass_constants.hpp"

namespace pace::gl {

namespace {

GLenum gl_compare(compare_op op) {
    switch (op) {
        case compare_op::never: return GL_NEVER;
        case compare_op::less: return GL_LESS;
        case compare_op::less_equal: return GL_LEQUAL;
        case compare_op::equal: return GL_EQUAL;
        case compare_op::greater: return GL_GREATER;
        case compare_op::always: return GL_ALWAYS;
    }
    return GL_LESS;
}

}  // namespace

void gl_device::begin_frame() {
    // The ring region of this frame must be free: the GPU finished with it frames_in_flight ago.
    frames.slot = std::uint32_t(frames.index % frames_in_flight);
    if (GLsync& fence = frames.fences[frames.slot]) {
        profiler::zone wait(profiler_, stage::present);
        if (api.ClientWaitSync(fence, 0, 0) == GL_TIMEOUT_EXPIRED) {
            ++stats.gl.ring_stalls;
            api.ClientWaitSync(fence, GL_SYNC_FLUSH_COMMANDS_BIT, 5'000'000'000ull);
        }
        api.DeleteSync(fence);
        fence = nullptr;
    }
    frames.constants_used = 0;
    begin_frame_timers();
    frames.state = {};
    frames.state.open = true;
    frames.state.errors_before = stats.backend.errors;
}

status gl_device::execute_part(const command_stream& part) {
    bind_context();
    if (!frames.state.open) begin_frame();
    return run(part);
}

status gl_device::execute(const command_stream& stream) {
    status first = execute_part(stream);
    if (context_->is_window()) {
        std::uint32_t w = 0, h = 0;
        context_->framebuffer_size(w, h);
        api.BlitNamedFramebuffer(pools.default_target.fbo, 0, 0, 0, GLint(pools.default_target.width), GLint(pools.default_target.height),
                                 0, 0, GLint(w), GLint(h), GL_COLOR_BUFFER_BIT, GL_NEAREST);
        api.BindFramebuffer(GL_FRAMEBUFFER, 0);  // the window's own framebuffer, for whatever draws after
    }
    end_frame_timers();
    {
        // GL has no explicit submit; the flush hands the frame to the driver now, so it renders
        // while the application builds the next one.
        profiler::zone submit(profiler_, stage::submit);
        frames.fences[frames.slot] = api.FenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
        api.Flush();
    }
    if (context_->is_window()) {
        profiler::zone present(profiler_, stage::present);
        context_->present();
    }
    ++frames.index;
    ++stats.backend.frames;
    if (first.ok() && stats.backend.errors != frames.state.errors_before)
        first = make_error(log_code::backend_message, "GL reported " + std::to_string(stats.backend.errors - frames.state.errors_before) +
                                                          " error(s) this frame (see log)");
    frames.state = {};
    return first;
}

// One member per command (command_stream.hpp's command_executor). The stream arrives checked by
// the validating layer; the guards left here only keep a missing object from being dereferenced.
struct gl_executor {
    gl_device& d;
    const command_stream& stream;
    gl_api& gl = d.api;
    state_cache& st = d.frames.state.cache;  // the frame's state carries over from part to part

    void set_flag(int& cached, int want, GLenum cap) {
        if (cached == want) {
            ++d.stats.gl.redundant_skipped;
            return;
        }
        want ? gl.Enable(cap) : gl.Disable(cap);
        cached = want;
    }
    void set_depth_write(bool on) {
        if (st.depth_write == int(on)) return;
        gl.DepthMask(on ? GL_TRUE : GL_FALSE);
        st.depth_write = int(on);
    }
    void bind_ubo(GLuint index, GLuint buffer, GLintptr offset, GLsizeiptr size) {
        const binding b{buffer, offset, GLsizei(size)};
        if (st.ubo[index] == b) {
            ++d.stats.gl.redundant_skipped;
            return;
        }
        gl.BindBufferRange(GL_UNIFORM_BUFFER, index, buffer, offset, size);
        st.ubo[index] = b;
    }
    GLintptr at(const gl_buffer& b, std::uint64_t offset) const {
        return GLintptr(b.storage.offset + d.ring_base(b) + offset);
    }

    void execute(const begin_pass_cmd& c) {
        const gl_target* t = d.target_of(c.target);
        if (!t) t = &d.pools.default_target;
        d.frames.state.in_pass = true;
        st.target = t;
        const std::string_view label = stream.text(c.label);
        gl.PushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, GLsizei(label.size()), label.data());
        d.pass_timer(std::string(label), true);
        if (st.fbo != t->fbo) {
            gl.BindFramebuffer(GL_FRAMEBUFFER, t->fbo);
            st.fbo = t->fbo;
        }
        set_flag(st.srgb, t->format == texture_format::srgb8_alpha8, GL_FRAMEBUFFER_SRGB);
        set_flag(st.scissor, 0, GL_SCISSOR_TEST);  // clears and draws start unclipped
        gl.Viewport(0, 0, GLsizei(t->width), GLsizei(t->height));
        if ((c.clear_flags & clear_color_bit) && t->color.valid()) {
            gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
            gl.ClearNamedFramebufferfv(t->fbo, GL_COLOR, 0, glm::value_ptr(c.clear_color));
        }
        if ((c.clear_flags & clear_depth_bit) && t->depth) {
            set_depth_write(true);  // glClear honours the depth mask
            gl.ClearNamedFramebufferfv(t->fbo, GL_DEPTH, 0, &c.clear_depth);
        }
    }
    void execute(const end_pass_cmd&) {
        // A multisampled target's samples resolve into its colour texture.
        if (st.target && st.target->resolve_fbo) {
            const GLint w = GLint(st.target->width), h = GLint(st.target->height);
            set_flag(st.scissor, 0, GL_SCISSOR_TEST);  // the blit honours the scissor
            gl.BlitNamedFramebuffer(st.target->fbo, st.target->resolve_fbo, 0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        }
        d.pass_timer({}, false);
        gl.PopDebugGroup();
        d.frames.state.in_pass = false;
    }
    void execute(const set_viewport_cmd& c) { gl.Viewport(c.x, c.y, c.width, c.height); }
    void execute(const set_scissor_cmd& c) {
        set_flag(st.scissor, c.enabled ? 1 : 0, GL_SCISSOR_TEST);
        if (c.enabled) gl.Scissor(c.x, c.y, c.width, c.height);
    }
    void execute(const bind_pipeline_cmd& c) {
        const std::size_t* index = d.pipes.handles.get(c.pipeline);
        st.pipeline = index ? &d.pipes.objects[*index] : nullptr;
        if (!st.pipeline) return;
        const gl_pipeline_object& p = *st.pipeline;
        const pipeline_desc& pd = p.desc;
        if (st.program != p.program) gl.UseProgram(st.program = p.program);
        else ++d.stats.gl.redundant_skipped;
        if (st.vao != p.vao) gl.BindVertexArray(st.vao = p.vao);
        else ++d.stats.gl.redundant_skipped;
        set_flag(st.cull, pd.cull != cull_mode::none, GL_CULL_FACE);
        if (pd.cull != cull_mode::none) gl.CullFace(pd.cull == cull_mode::back ? GL_BACK : GL_FRONT);
        set_flag(st.depth_test, pd.depth_test && st.target && st.target->depth, GL_DEPTH_TEST);
        set_depth_write(pd.depth_write);
        if (st.depth_func != int(pd.depth_compare)) {
            gl.DepthFunc(gl_compare(pd.depth_compare));
            st.depth_func = int(pd.depth_compare);
        }
        if (st.blend != int(pd.blend)) {
            if (pd.blend == blend_mode::opaque) {
                gl.Disable(GL_BLEND);
            } else {
                gl.Enable(GL_BLEND);
                if (pd.blend == blend_mode::alpha)
                    gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
                else
                    gl.BlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
            }
            st.blend = int(pd.blend);
        }
    }
    void execute(const bind_vertex_buffer_cmd& c) {
        if (const gl_buffer* b = d.pools.buffers.get(c.buffer); b && c.stream < vertex_format::max_streams)
            st.vertex[c.stream] = {b->storage.buffer, at(*b, c.offset), 0};
    }
    void execute(const bind_index_buffer_cmd& c) {
        if (const gl_buffer* b = d.pools.buffers.get(c.buffer)) {
            st.elements = b->storage.buffer;
            st.element_offset = std::uint64_t(at(*b, c.offset));
            st.element_type = c.format == std::uint32_t(index_type::u16) ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT;
        }
    }
    void execute(const bind_instances_cmd& c) {
        if (const gl_buffer* b = d.pools.buffers.get(c.buffer)) st.instances = {b->storage.buffer, at(*b, c.offset), GLsizei(instance_stride)};
    }
    void execute(const set_pass_constants_cmd& c) {
        const std::uint64_t align = std::uint64_t(d.caps.ubo_alignment);
        const std::uint64_t slot = (d.frames.constants_used + align - 1) / align * align;
        // The ring's capacity is this backend's own limit: passes past it in one frame are reported.
        if (slot + c.data.size > d.frames.constants_slot_size) {
            (void)d.report(make_error(log_code::out_of_range, "set_pass_constants: more passes in one frame than the " +
                                                                  std::to_string(d.frames.constants_slot_size) + "-byte ring holds"));
            return;
        }
        const std::uint64_t offset = std::uint64_t(d.frames.slot) * d.frames.constants_slot_size + slot;
        std::memcpy(d.frames.constants_mapped + offset, stream.data(c.data).data(), c.data.size);
        d.frames.constants_used = slot + c.data.size;
        bind_ubo(0, d.frames.constants_ring, GLintptr(offset), GLsizeiptr(c.data.size));
    }
    void execute(const bind_parameters_cmd& c) {
        const gl_parameters* p = d.pools.parameters.get(c.parameters);
        if (!p) return;
        if (p->constants.buffer) bind_ubo(1, p->constants.buffer, GLintptr(p->constants.offset), GLsizeiptr(p->constants_size));
        for (GLuint unit = 0; unit < p->textures.size(); ++unit) {
            const gl_texture* t = d.pools.textures.get(p->textures[unit].texture);
            if (!t) continue;
            const GLuint sampler = d.sampler_for(p->textures[unit].sampler);
            if (st.units[unit] == std::make_pair(t->name, sampler)) {
                ++d.stats.gl.redundant_skipped;
                continue;
            }
            gl.BindTextureUnit(unit, t->name);
            gl.BindSampler(unit, sampler);
            st.units[unit] = {t->name, sampler};
        }
    }
    void execute(const update_buffer_cmd& c) { (void)d.update_buffer(c.buffer, c.offset, stream.data(c.data)); }
    // The bound pipeline's vertex array given the latest vertex, instance and index binds; the
    // primitive mode, or 0 when nothing can be drawn.
    GLenum prepare_draw() {
        const gl_pipeline_object* p = st.pipeline;
        if (!p || !st.elements) return 0;
        auto& bound = st.vao_bindings[p->vao];
        const std::uint32_t streams = p->desc.format.stream_count();
        for (std::uint32_t s = 0; s < streams; ++s) {
            const binding want{st.vertex[s].buffer, st.vertex[s].offset, GLsizei(p->strides[s])};
            if (bound[s] == want) continue;
            gl.VertexArrayVertexBuffer(p->vao, s, want.buffer, want.offset, want.stride);
            bound[s] = want;
        }
        if (!(bound[vertex_format::max_streams] == st.instances)) {
            gl.VertexArrayVertexBuffer(p->vao, instance_binding, st.instances.buffer, st.instances.offset, st.instances.stride);
            bound[vertex_format::max_streams] = st.instances;
        }
        if (auto& e = st.vao_elements[p->vao]; e != st.elements) gl.VertexArrayElementBuffer(p->vao, e = st.elements);
        return p->desc.primitive == primitive_type::lines ? GL_LINES : GL_TRIANGLES;
    }
    void execute(const draw_indexed_cmd& c) {
        const GLenum mode = prepare_draw();
        if (!mode) return;
        const std::uint64_t index_size = st.element_type == GL_UNSIGNED_SHORT ? 2 : 4;
        gl.DrawElementsInstancedBaseVertexBaseInstance(
            mode, GLsizei(c.index_count), st.element_type,
            reinterpret_cast<const void*>(st.element_offset + std::uint64_t(c.first_index) * index_size),
            GLsizei(c.instance_count), c.base_vertex, c.first_instance);
        ++d.stats.backend.draws;
    }
    void bind_indirect(GLenum target, GLuint buffer) {
        GLuint& cached = target == GL_DRAW_INDIRECT_BUFFER ? st.draw_indirect : target == GL_PARAMETER_BUFFER_ARB ? st.parameter
                                                                                                                 : st.dispatch_indirect;
        if (cached != buffer) gl.BindBuffer(target, cached = buffer);
    }
    void execute(const draw_indexed_indirect_cmd& c) {
        const gl_buffer* b = d.pools.buffers.get(c.buffer);
        const GLenum mode = prepare_draw();
        if (!mode || !b) return;
        bind_indirect(GL_DRAW_INDIRECT_BUFFER, b->storage.buffer);
        gl.MultiDrawElementsIndirect(mode, st.element_type, reinterpret_cast<const void*>(at(*b, c.offset)),
                                     GLsizei(c.draw_count), GLsizei(c.stride));
        d.stats.backend.draws += c.draw_count;
        ++d.stats.gl.indirect_draws;
    }
    void execute(const draw_indexed_indirect_count_cmd& c) {
        const gl_buffer* b = d.pools.buffers.get(c.buffer);
        const gl_buffer* n = d.pools.buffers.get(c.count_buffer);
        const GLenum mode = prepare_draw();
        if (!mode || !b || !n) return;
        if (!d.caps.indirect_count) {
            (void)d.report(make_error(log_code::unsupported, "draw_indexed_indirect_count: the context has neither GL 4.6 "
                                                             "nor ARB_indirect_parameters"));
            return;
        }
        bind_indirect(GL_DRAW_INDIRECT_BUFFER, b->storage.buffer);
        bind_indirect(GL_PARAMETER_BUFFER_ARB, n->storage.buffer);
        gl.MultiDrawElementsIndirectCountARB(mode, st.element_type, reinterpret_cast<const void*>(at(*b, c.offset)),
                                             at(*n, c.count_offset), GLsizei(c.max_draws), GLsizei(c.stride));
        ++d.stats.gl.indirect_draws;
    }
    void execute(const bind_compute_pipeline_cmd& c) {
        const std::size_t* index = d.pipes.handles.get(c.pipeline);
        if (!index || !d.pipes.objects[*index].compute) return;
        // GL has one program binding: a pass's bind_pipeline sets its own again.
        st.pipeline = nullptr;
        if (st.program != d.pipes.objects[*index].program) gl.UseProgram(st.program = d.pipes.objects[*index].program);
    }
    void execute(const bind_storage_cmd& c) {
        const gl_buffer* b = d.pools.buffers.get(c.buffer);
        if (!b || c.slot >= st.storage.size()) return;
        const binding want{b->storage.buffer, at(*b, c.offset), GLsizei(c.size ? c.size : b->size - c.offset)};
        if (st.storage[c.slot] == want) {
            ++d.stats.gl.redundant_skipped;
            return;
        }
        gl.BindBufferRange(GL_SHADER_STORAGE_BUFFER, c.slot, want.buffer, want.offset, want.stride);
        st.storage[c.slot] = want;
        ++d.stats.gl.storage_binds;
    }
    void execute(const dispatch_cmd& c) {
        gl.DispatchCompute(c.x, c.y, c.z);
        ++d.stats.gl.dispatches;
    }
    void execute(const dispatch_indirect_cmd& c) {
        const gl_buffer* b = d.pools.buffers.get(c.buffer);
        if (!b) return;
        bind_indirect(GL_DISPATCH_INDIRECT_BUFFER, b->storage.buffer);
        gl.DispatchComputeIndirect(at(*b, c.offset));
        ++d.stats.gl.dispatches;
    }
    // GL orders its own calls; only shader writes (incoherent) need a barrier, whose bits name
    // how the memory is read next (the CPU's reads of a persistent mapping included).
    void execute(const barrier_cmd& c) {
        GLbitfield bits = 0;
        if (c.after & access::host_read) bits |= GL_CLIENT_MAPPED_BUFFER_BARRIER_BIT;
        if (!(c.before & access::compute_write)) {
            if (bits) gl.MemoryBarrier(bits);
            return;
        }
        if (c.after & (access::compute_read | access::compute_write | access::graphics_read)) bits |= GL_SHADER_STORAGE_BARRIER_BIT;
        if (c.after & access::indirect) bits |= GL_COMMAND_BARRIER_BIT;
        if (c.after & access::vertex_input) bits |= GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT | GL_ELEMENT_ARRAY_BARRIER_BIT;
        if (c.after & access::transfer) bits |= GL_BUFFER_UPDATE_BARRIER_BIT;
        if (bits) gl.MemoryBarrier(bits);
    }
    // GL orders an update after the draws before it: they read the old contents.
    void execute(const update_parameters_cmd& c) {
        const gl_parameters* p = d.pools.parameters.get(c.parameters);
        if (!p || !p->constants.buffer) return;
        gl.NamedBufferSubData(p->constants.buffer, GLintptr(p->constants.offset), GLsizeiptr(c.data.size),
                              stream.data(c.data).data());
    }
    void execute(const update_texture_cmd& c) {
        if (const gl_texture* t = d.pools.textures.get(c.texture))
            d.upload_texels(*t, c.x, c.y, c.width, c.height, stream.data(c.data).data());
    }
    void execute(const copy_buffer_cmd& c) {
        const gl_buffer* from = d.pools.buffers.get(c.source);
        const gl_buffer* to = d.pools.buffers.get(c.destination);
        if (from && to)
            gl.CopyNamedBufferSubData(from->storage.buffer, to->storage.buffer, at(*from, c.source_offset),
                                      at(*to, c.destination_offset), GLsizeiptr(c.size));
    }
    void execute(const copy_depth_cmd& c) {
        const gl_target* t = c.target.valid() ? d.target_of(c.target) : &d.pools.default_target;
        const gl_buffer* b = d.pools.buffers.get(c.buffer);
        if (!t || !b || !t->depth || t->ms_depth || t->desc.depth_format != texture_format::depth32f) return;
        // Into the buffer as a pixel pack buffer; rows bottom row first: Pace's memory order.
        gl.BindFramebuffer(GL_READ_FRAMEBUFFER, t->fbo);
        gl.BindBuffer(GL_PIXEL_PACK_BUFFER, b->storage.buffer);
        gl.ReadPixels(0, 0, GLsizei(t->width), GLsizei(t->height), GL_DEPTH_COMPONENT, GL_FLOAT,
                      reinterpret_cast<void*>(at(*b, c.offset)));
        gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
        // Back to the pass's framebuffer; none bound yet in this stream (~0): the one just read.
        if (st.fbo != ~0u) gl.BindFramebuffer(GL_READ_FRAMEBUFFER, st.fbo);
    }
    void execute(const fill_buffer_cmd& c) {
        const gl_buffer* b = d.pools.buffers.get(c.buffer);
        if (!b) return;
        const GLsizeiptr size = GLsizeiptr(c.size ? c.size : b->size - c.offset);
        gl.ClearNamedBufferSubData(b->storage.buffer, GL_R32UI, at(*b, c.offset), size, GL_RED_INTEGER, GL_UNSIGNED_INT, &c.value);
    }
    void execute(const debug_group_begin_cmd& c) {
        const std::string_view label = stream.text(c.label);
        gl.PushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, GLsizei(label.size()), label.data());
    }
    void execute(const debug_group_end_cmd&) { gl.PopDebugGroup(); }
    void execute(const timestamp_cmd& c) {
        d.pass_timer("timestamp " + std::to_string(c.query), true);
        d.pass_timer({}, false);
    }
    // GL executes a pass's ranges in order, as they come: a range is a boundary only.
    void execute(const begin_range_cmd&) {}
};

status gl_device::run(const command_stream& stream) {
    const std::uint64_t errors_before = stats.backend.errors;
    gl_executor e{*this, stream};
    stats.backend.commands += stream.command_count();
    execute_commands(stream, e);
    if (stats.backend.errors != errors_before)
        return make_error(log_code::backend_message, "GL reported " + std::to_string(stats.backend.errors - errors_before) +
                                                         " error(s) in this part (see log)");
    return {};
}

}  // namespace pace::gl
