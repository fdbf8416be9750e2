// Executing a command stream on GL. A small state cache sits between the commands and GL, so
// a bind of what is already bound costs nothing; vertex buffer bindings are applied to the
// pipeline's vertex array at draw time, since pipelines of one vertex format share it.
#include <cstring>

#include "gl_device.hpp"
#include "pace/pass_constants.hpp"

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
    frame_slot_ = std::uint32_t(frame_index_ % frames_in_flight);
    if (GLsync& fence = fences_[frame_slot_]) {
        profiler::zone wait(profiler_, stage::present);
        if (gl_.ClientWaitSync(fence, 0, 0) == GL_TIMEOUT_EXPIRED) {
            ++gl_stats_.ring_stalls;
            gl_.ClientWaitSync(fence, GL_SYNC_FLUSH_COMMANDS_BIT, 5'000'000'000ull);
        }
        gl_.DeleteSync(fence);
        fence = nullptr;
    }
    constants_used_ = 0;
    begin_frame_timers();
    frame_ = {};
    frame_.open = true;
    frame_.errors_before = counters_.errors;
}

status gl_device::execute_part(const command_stream& part) {
    bind_context();
    if (!frame_.open) begin_frame();
    return run(part);
}

status gl_device::execute(const command_stream& stream) {
    status first = execute_part(stream);
    if (frame_.in_pass) {
        error e = report(make_error(log_code::invalid_argument, "stream ends inside a pass"));
        if (first.ok()) first = std::move(e);
    }
    if (context_->is_window()) {
        std::uint32_t w = 0, h = 0;
        context_->framebuffer_size(w, h);
        gl_.BlitNamedFramebuffer(default_target_.fbo, 0, 0, 0, GLint(default_target_.width), GLint(default_target_.height),
                                 0, 0, GLint(w), GLint(h), GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    end_frame_timers();
    {
        // GL has no explicit submit; the flush hands the frame to the driver now, so it renders
        // while the application builds the next one.
        profiler::zone submit(profiler_, stage::submit);
        fences_[frame_slot_] = gl_.FenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
        gl_.Flush();
    }
    if (context_->is_window()) {
        profiler::zone present(profiler_, stage::present);
        context_->present();
    }
    ++frame_index_;
    ++counters_.frames;
    if (first.ok() && counters_.errors != frame_.errors_before)
        first = make_error(log_code::backend_message, "GL reported " + std::to_string(counters_.errors - frame_.errors_before) +
                                                          " error(s) this frame (see log)");
    frame_ = {};
    return first;
}

status gl_device::run(const command_stream& stream) {
    status first;
    auto fail = [&](error e) {
        e = report(std::move(e));
        if (first.ok()) first = std::move(e);
    };
    // The frame's state carries over from part to part.
    state_cache& st = frame_.cache;
    auto set_flag = [&](int& cached, int want, GLenum cap) {
        if (cached == want) {
            ++gl_stats_.redundant_skipped;
            return;
        }
        want ? gl_.Enable(cap) : gl_.Disable(cap);
        cached = want;
    };
    auto set_depth_write = [&](bool on) {
        if (st.depth_write == int(on)) return;
        gl_.DepthMask(on ? GL_TRUE : GL_FALSE);
        st.depth_write = int(on);
    };
    auto bind_ubo = [&](GLuint index, GLuint buffer, GLintptr offset, GLsizeiptr size) {
        const binding b{buffer, offset, GLsizei(size)};
        if (st.ubo[index] == b) {
            ++gl_stats_.redundant_skipped;
            return;
        }
        gl_.BindBufferRange(GL_UNIFORM_BUFFER, index, buffer, offset, size);
        st.ubo[index] = b;
    };
    auto buffer_of = [&](buffer_handle h, const char* where) -> const gl_buffer* {
        const gl_buffer* b = buffers_.get(h);
        if (!b)
            fail(make_error(buffers_.state(h) == handle_state::stale ? log_code::stale_handle : log_code::invalid_handle,
                            std::string(where) + ": buffer handle " + std::to_string(h.index) + ":" +
                                std::to_string(h.generation) + " is not live"));
        return b;
    };
    bool& in_pass = frame_.in_pass;

    dispatch(stream, [&](const auto& c) {
        using C = std::remove_cvref_t<decltype(c)>;
        ++counters_.commands;
        if constexpr (std::is_same_v<C, begin_pass_cmd>) {
            const gl_target* t = target_of(c.target);
            if (!t) {
                fail(make_error(log_code::stale_handle, "begin_pass: render target handle is not live"));
                t = &default_target_;
            }
            in_pass = true;
            st.target = t;
            const std::string_view label = stream.text(c.label);
            gl_.PushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, GLsizei(label.size()), label.data());
            pass_timer(std::string(label), true);
            if (st.fbo != t->fbo) {
                gl_.BindFramebuffer(GL_FRAMEBUFFER, t->fbo);
                st.fbo = t->fbo;
            }
            set_flag(st.srgb, t->format == texture_format::srgb8_alpha8, GL_FRAMEBUFFER_SRGB);
            set_flag(st.scissor, 0, GL_SCISSOR_TEST);  // clears and draws start unclipped
            gl_.Viewport(0, 0, GLsizei(t->width), GLsizei(t->height));
            if ((c.clear_flags & clear_color_bit) && t->color.valid()) {
                gl_.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
                gl_.ClearNamedFramebufferfv(t->fbo, GL_COLOR, 0, glm::value_ptr(c.clear_color));
            }
            if ((c.clear_flags & clear_depth_bit) && t->depth) {
                set_depth_write(true);  // glClear honours the depth mask
                gl_.ClearNamedFramebufferfv(t->fbo, GL_DEPTH, 0, &c.clear_depth);
            }
        } else if constexpr (std::is_same_v<C, end_pass_cmd>) {
            if (!in_pass) fail(make_error(log_code::invalid_argument, "end_pass outside a pass"));
            pass_timer({}, false);
            gl_.PopDebugGroup();
            in_pass = false;
        } else if constexpr (std::is_same_v<C, set_viewport_cmd>) {
            gl_.Viewport(c.x, c.y, c.width, c.height);
        } else if constexpr (std::is_same_v<C, set_scissor_cmd>) {
            set_flag(st.scissor, c.enabled ? 1 : 0, GL_SCISSOR_TEST);
            if (c.enabled) gl_.Scissor(c.x, c.y, c.width, c.height);
        } else if constexpr (std::is_same_v<C, bind_pipeline_cmd>) {
            const std::size_t* index = pipelines_.get(c.pipeline);
            if (!index) {
                fail(make_error(log_code::stale_handle, "bind_pipeline: pipeline handle is not live"));
                st.pipeline = nullptr;
                return;
            }
            const gl_pipeline_object& p = pipeline_objects_[*index];
            st.pipeline = &p;
            const pipeline_desc& d = p.desc;
            if (st.program != p.program) gl_.UseProgram(st.program = p.program);
            else ++gl_stats_.redundant_skipped;
            if (st.vao != p.vao) gl_.BindVertexArray(st.vao = p.vao);
            else ++gl_stats_.redundant_skipped;
            set_flag(st.cull, d.cull != cull_mode::none, GL_CULL_FACE);
            if (d.cull != cull_mode::none) gl_.CullFace(d.cull == cull_mode::back ? GL_BACK : GL_FRONT);
            set_flag(st.depth_test, d.depth_test && st.target && st.target->depth, GL_DEPTH_TEST);
            set_depth_write(d.depth_write);
            if (st.depth_func != int(d.depth_compare)) {
                gl_.DepthFunc(gl_compare(d.depth_compare));
                st.depth_func = int(d.depth_compare);
            }
            if (st.blend != int(d.blend)) {
                if (d.blend == blend_mode::opaque) {
                    gl_.Disable(GL_BLEND);
                } else {
                    gl_.Enable(GL_BLEND);
                    if (d.blend == blend_mode::alpha)
                        gl_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
                    else
                        gl_.BlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
                }
                st.blend = int(d.blend);
            }
        } else if constexpr (std::is_same_v<C, bind_vertex_buffer_cmd>) {
            if (c.stream >= vertex_format::max_streams) {
                fail(make_error(log_code::out_of_range, "bind_vertex_buffer: stream " + std::to_string(c.stream)));
                return;
            }
            if (const gl_buffer* b = buffer_of(c.buffer, "bind_vertex_buffer"))
                st.vertex[c.stream] = {b->storage.buffer, GLintptr(b->storage.offset + ring_base(*b) + c.offset), 0};
        } else if constexpr (std::is_same_v<C, bind_index_buffer_cmd>) {
            if (const gl_buffer* b = buffer_of(c.buffer, "bind_index_buffer")) {
                st.elements = b->storage.buffer;
                st.element_offset = b->storage.offset + ring_base(*b) + c.offset;
                st.element_type = c.format == std::uint32_t(index_type::u16) ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT;
            }
        } else if constexpr (std::is_same_v<C, bind_instances_cmd>) {
            if (const gl_buffer* b = buffer_of(c.buffer, "bind_instances"))
                st.instances = {b->storage.buffer, GLintptr(b->storage.offset + ring_base(*b) + c.offset), 64};
        } else if constexpr (std::is_same_v<C, set_pass_constants_cmd>) {
            const std::uint64_t slot = (constants_used_ + std::uint64_t(ubo_alignment_) - 1) /
                                       std::uint64_t(ubo_alignment_) * std::uint64_t(ubo_alignment_);
            if (c.data.size != sizeof(pass_constants) || slot + c.data.size > constants_slot_size_) {
                fail(make_error(log_code::out_of_range, "set_pass_constants: " + std::to_string(c.data.size) +
                                                            " bytes, or too many passes in one frame"));
                return;
            }
            const std::uint64_t at = std::uint64_t(frame_slot_) * constants_slot_size_ + slot;
            std::memcpy(constants_mapped_ + at, stream.data(c.data).data(), c.data.size);
            constants_used_ = slot + c.data.size;
            bind_ubo(0, constants_ring_, GLintptr(at), GLsizeiptr(c.data.size));
        } else if constexpr (std::is_same_v<C, bind_parameters_cmd>) {
            const gl_parameters* p = parameters_.get(c.parameters);
            if (!p) {
                fail(make_error(log_code::stale_handle, "bind_parameters: parameter block handle is not live"));
                return;
            }
            if (p->constants.buffer)
                bind_ubo(1, p->constants.buffer, GLintptr(p->constants.offset), GLsizeiptr(p->constants_size));
            for (GLuint unit = 0; unit < p->textures.size(); ++unit) {
                const gl_texture* t = textures_.get(p->textures[unit].texture);
                if (!t) {
                    fail(make_error(log_code::stale_handle, "bind_parameters: a texture of the block is gone"));
                    continue;
                }
                const GLuint sampler = sampler_for(p->textures[unit].sampler);
                if (st.units[unit] == std::make_pair(t->name, sampler)) {
                    ++gl_stats_.redundant_skipped;
                    continue;
                }
                gl_.BindTextureUnit(unit, t->name);
                gl_.BindSampler(unit, sampler);
                st.units[unit] = {t->name, sampler};
            }
        } else if constexpr (std::is_same_v<C, update_buffer_cmd>) {
            if (status s = update_buffer(c.buffer, c.offset, stream.data(c.data)); !s) fail(s.err());
        } else if constexpr (std::is_same_v<C, draw_indexed_cmd>) {
            const gl_pipeline_object* p = st.pipeline;
            if (!in_pass || !p || !st.elements) {
                fail(make_error(log_code::invalid_argument, "draw_indexed outside a pass or without pipeline and index buffer"));
                return;
            }
            auto& bound = st.vao_bindings[p->vao];
            const std::uint32_t streams = p->desc.format.stream_count();
            for (std::uint32_t s = 0; s < streams; ++s) {
                const binding want{st.vertex[s].buffer, st.vertex[s].offset, GLsizei(p->strides[s])};
                if (bound[s] == want) continue;
                gl_.VertexArrayVertexBuffer(p->vao, s, want.buffer, want.offset, want.stride);
                bound[s] = want;
            }
            if (!(bound[vertex_format::max_streams] == st.instances)) {
                gl_.VertexArrayVertexBuffer(p->vao, instance_binding, st.instances.buffer, st.instances.offset,
                                            st.instances.stride);
                bound[vertex_format::max_streams] = st.instances;
            }
            if (auto& e = st.vao_elements[p->vao]; e != st.elements) gl_.VertexArrayElementBuffer(p->vao, e = st.elements);
            const std::uint64_t index_size = st.element_type == GL_UNSIGNED_SHORT ? 2 : 4;
            const GLenum mode = p->desc.primitive == primitive_type::lines ? GL_LINES : GL_TRIANGLES;
            gl_.DrawElementsInstancedBaseVertexBaseInstance(
                mode, GLsizei(c.index_count), st.element_type,
                reinterpret_cast<const void*>(st.element_offset + std::uint64_t(c.first_index) * index_size),
                GLsizei(c.instance_count), c.base_vertex, c.first_instance);
            ++counters_.draws;
        } else if constexpr (std::is_same_v<C, debug_group_begin_cmd>) {
            const std::string_view label = stream.text(c.label);
            gl_.PushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, GLsizei(label.size()), label.data());
        } else if constexpr (std::is_same_v<C, debug_group_end_cmd>) {
            gl_.PopDebugGroup();
        } else if constexpr (std::is_same_v<C, timestamp_cmd>) {
            pass_timer("timestamp " + std::to_string(c.query), true);
            pass_timer({}, false);
        }
    });
    return first;
}

}  // namespace pace::gl
