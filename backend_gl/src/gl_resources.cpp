// Buffers, textures, samplers, render targets and parameter blocks.
#include <algorithm>
#include <cstring>

#include "pace/device/handle_error.hpp"

#include "gl_device.hpp"

namespace pace::gl {

namespace {


GLenum internal_format(texture_format f) {
    switch (f) {
        case texture_format::rgba8: return GL_RGBA8;
        case texture_format::srgb8_alpha8: return GL_SRGB8_ALPHA8;
        case texture_format::depth32f: return GL_DEPTH_COMPONENT32F;
        case texture_format::rgba16f: return GL_RGBA16F;
        case texture_format::rgba32f: return GL_RGBA32F;
        case texture_format::r32f: return GL_R32F;
        case texture_format::r32ui: return GL_R32UI;
        case texture_format::depth24_stencil8: return GL_DEPTH24_STENCIL8;
    }
    return GL_RGBA8;
}

// The client format and type of a texture's texels as Pace gives them.
std::pair<GLenum, GLenum> upload_format(texture_format f) {
    switch (f) {
        case texture_format::rgba8:
        case texture_format::srgb8_alpha8: return {GL_RGBA, GL_UNSIGNED_BYTE};
        case texture_format::depth32f: return {GL_DEPTH_COMPONENT, GL_FLOAT};
        case texture_format::rgba16f: return {GL_RGBA, GL_HALF_FLOAT};
        case texture_format::rgba32f: return {GL_RGBA, GL_FLOAT};
        case texture_format::r32f: return {GL_RED, GL_FLOAT};
        case texture_format::r32ui: return {GL_RED_INTEGER, GL_UNSIGNED_INT};
        case texture_format::depth24_stencil8: return {GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8};
    }
    return {GL_RGBA, GL_UNSIGNED_BYTE};
}

std::uint32_t mip_levels(std::uint32_t w, std::uint32_t h) {
    std::uint32_t levels = 1;
    while ((w | h) >> levels) ++levels;
    return levels;
}

}  // namespace

std::uint64_t gl_device::ring_base(const gl_buffer& b) const {
    return b.usage == buffer_usage::dynamic_discardable ? std::uint64_t(frames.slot) * b.size : 0;
}

result<buffer_handle> gl_device::create_buffer(const buffer_desc& d) {
    bind_context();
    auto checked = checked_size(d);
    if (!checked) return checked.err();
    const std::uint64_t size = *checked;
    gl_buffer b{d.name, d.usage, size, {}, nullptr, false};
    // Indirect draws index from the start of the bound index buffer (GL has no index offset
    // beside the records' first_index), and storage buffers take their own alignment: both get
    // buffers of their own, never a pool's range.
    const bool own = d.kind == buffer_kind::index || d.kind == buffer_kind::storage;
    const buffer_usage usage = own && (d.usage == buffer_usage::static_ || d.usage == buffer_usage::static_write_only)
                                   ? buffer_usage::dynamic_write_only
                                   : d.usage;
    b.charged = usage == buffer_usage::dynamic_discardable ? saturating_mul(size, frames_in_flight) : size;
    const std::string what = "buffer '" + d.name + "' (" + format_bytes(b.charged) + ")";
    if (status s = ledger_.allocate(b.charged, what); !s) return s.err();
    // A failure past here gives back what was charged and made.
    auto failed = [&](error e) {
        if (b.pooled) pool_->free(b.storage);
        else if (b.storage.buffer) api.DeleteBuffers(1, &b.storage.buffer);
        ledger_.free(b.charged);
        return e;
    };
    switch (usage) {
        case buffer_usage::static_:
        case buffer_usage::static_write_only:
            // Written once: a range of a shared pool buffer.
            b.storage = pool_->allocate(size);
            b.pooled = true;
            if (!d.initial_data.empty())
                api.NamedBufferSubData(b.storage.buffer, GLintptr(b.storage.offset), GLsizeiptr(d.initial_data.size()),
                                       d.initial_data.data());
            break;
        case buffer_usage::dynamic:
        case buffer_usage::dynamic_write_only: {
            api.CreateBuffers(1, &b.storage.buffer);
            const GLbitfield flags = GL_DYNAMIC_STORAGE_BIT | (usage == buffer_usage::dynamic ? GL_MAP_READ_BIT : 0);
            api.NamedBufferStorage(b.storage.buffer, GLsizeiptr(size), nullptr, flags);
            if (!d.initial_data.empty())
                api.NamedBufferSubData(b.storage.buffer, 0, GLsizeiptr(d.initial_data.size()), d.initial_data.data());
            b.storage.size = size;
            label(GL_BUFFER, b.storage.buffer, d.name);
            break;
        }
        case buffer_usage::dynamic_discardable: {
            // Rewritten every frame: one region per frame in flight, persistently mapped, so the
            // CPU writes frame N+1 while the GPU may still read frame N.
            api.CreateBuffers(1, &b.storage.buffer);
            const GLbitfield flags = GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
            b.storage.size = size * frames_in_flight;
            api.NamedBufferStorage(b.storage.buffer, GLsizeiptr(b.storage.size), nullptr, flags);
            b.mapped = static_cast<std::byte*>(api.MapNamedBufferRange(b.storage.buffer, 0, GLsizeiptr(b.storage.size), flags));
            if (!b.mapped) return failed(make_error(log_code::device_creation_failed, "buffer '" + d.name + "': cannot map the ring"));
            for (std::uint32_t i = 0; i < frames_in_flight && !d.initial_data.empty(); ++i)
                std::memcpy(b.mapped + i * size, d.initial_data.data(), d.initial_data.size());
            label(GL_BUFFER, b.storage.buffer, d.name);
            break;
        }
        case buffer_usage::mapped: {
            // Written in place by the application, from any thread, while earlier frames draw
            // from other bytes of it: persistent and coherent, readable for captures.
            api.CreateBuffers(1, &b.storage.buffer);
            const GLbitfield flags = GL_MAP_WRITE_BIT | GL_MAP_READ_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
            b.storage.size = size;
            api.NamedBufferStorage(b.storage.buffer, GLsizeiptr(size), nullptr, flags);
            b.mapped = static_cast<std::byte*>(api.MapNamedBufferRange(b.storage.buffer, 0, GLsizeiptr(size), flags));
            if (!b.mapped) return failed(make_error(log_code::device_creation_failed, "buffer '" + d.name + "': cannot map it"));
            if (!d.initial_data.empty()) std::memcpy(b.mapped, d.initial_data.data(), d.initial_data.size());
            label(GL_BUFFER, b.storage.buffer, d.name);
            break;
        }
    }
    if (status s = allocation_error(what); !s) return failed(s.err());
    return pools.buffers.insert(std::move(b));
}

status gl_device::update_buffer(buffer_handle h, std::uint64_t offset, std::span<const std::byte> bytes) {
    bind_context();
    gl_buffer* b = pools.buffers.get(h);
    if (!b) return not_live(pools.buffers.state(h), "buffer", h);
    if (status s = check_update(b->name, b->size, offset, bytes.size()); !s) return s;
    if (bytes.empty()) return {};
    if (b->mapped)
        std::memcpy(b->mapped + ring_base(*b) + offset, bytes.data(), bytes.size());
    else
        api.NamedBufferSubData(b->storage.buffer, GLintptr(b->storage.offset + offset), GLsizeiptr(bytes.size()), bytes.data());
    return {};
}

result<std::vector<std::byte>> gl_device::read_buffer(buffer_handle h, std::uint64_t offset, std::uint64_t size) {
    gl_buffer* b = pools.buffers.get(h);
    if (!b) return not_live(pools.buffers.state(h), "read_buffer", "buffer", h);
    auto range = read_range(b->name, b->size, offset, size);
    if (!range) return range.err();
    std::vector<std::byte> out(*range);
    if (status s = read_buffer_into(h, offset, out); !s) return s.err();
    return out;
}

status gl_device::read_buffer_into(buffer_handle h, std::uint64_t offset, std::span<std::byte> into) {
    bind_context();
    gl_buffer* b = pools.buffers.get(h);
    if (!b) return not_live(pools.buffers.state(h), "read_buffer", "buffer", h);
    if (into.empty()) return {};
    auto range = read_range(b->name, b->size, offset, into.size());
    if (!range) return range.err();
    // Shader writes reach glGetBufferSubData only after a barrier for buffer updates.
    api.MemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    api.GetNamedBufferSubData(b->storage.buffer, GLintptr(b->storage.offset + ring_base(*b) + offset), GLsizeiptr(into.size()),
                              into.data());
    return {};
}

result<std::span<std::byte>> gl_device::map_buffer(buffer_handle h) {
    gl_buffer* b = pools.buffers.get(h);
    if (!b) return not_live(pools.buffers.state(h), "buffer", h);
    if (b->usage != buffer_usage::mapped) return not_mapped(b->name, b->usage);
    return std::span<std::byte>(b->mapped, std::size_t(b->size));
}

status gl_device::destroy(buffer_handle h) {
    bind_context();
    gl_buffer* b = pools.buffers.get(h);
    if (!b) return not_live(pools.buffers.state(h), "buffer", h);
    ledger_.free(b->charged);
    if (b->pooled) {
        pool_->free(b->storage);
    } else {
        // GL keeps the storage alive until in-flight commands that use it are done.
        if (b->mapped) api.UnmapNamedBuffer(b->storage.buffer);
        api.DeleteBuffers(1, &b->storage.buffer);
    }
    pools.buffers.erase(h);
    return {};
}

result<texture_handle> gl_device::create_texture(const texture_desc& d) {
    bind_context();
    if (!d.pixels.empty() && d.pixels.size() != std::size_t(d.width) * d.height * bytes_per_texel(d.format))
        return make_error(log_code::invalid_argument, "texture '" + d.name + "': " + std::to_string(d.pixels.size()) +
                                                          " bytes of pixels for " + std::to_string(d.width) + "x" +
                                                          std::to_string(d.height));
    gl_texture t{0, d.width, d.height, d.format, false, texture_bytes(d.width, d.height, d.format, d.generate_mipmaps)};
    const std::string what = "texture '" + d.name + "' (" + std::to_string(d.width) + "x" + std::to_string(d.height) + " " +
                             std::string(to_string(d.format)) + ")";
    if (status s = ledger_.allocate(t.charged, what); !s) return s.err();
    api.CreateTextures(GL_TEXTURE_2D, 1, &t.name);
    const std::uint32_t levels = d.generate_mipmaps ? mip_levels(d.width, d.height) : 1;
    api.TextureStorage2D(t.name, GLsizei(levels), internal_format(d.format), GLsizei(d.width), GLsizei(d.height));
    if (status s = allocation_error(what); !s) {
        api.DeleteTextures(1, &t.name);
        ledger_.free(t.charged);
        return s.err();
    }
    if (!d.pixels.empty()) {
        upload_texels(t, 0, 0, d.width, d.height, d.pixels.data());
        if (levels > 1) api.GenerateTextureMipmap(t.name);
    }
    label(GL_TEXTURE, t.name, d.name);
    return pools.textures.insert(t);
}

void gl_device::upload_texels(const gl_texture& t, std::uint32_t x, std::uint32_t y, std::uint32_t width,
                              std::uint32_t height, const void* texels) {
    const auto [fmt, type] = upload_format(t.format);
    api.TextureSubImage2D(t.name, 0, GLint(x), GLint(y), GLsizei(width), GLsizei(height), fmt, type, texels);
}

status gl_device::destroy(texture_handle h) {
    bind_context();
    gl_texture* t = pools.textures.get(h);
    if (!t) return not_live(pools.textures.state(h), "texture", h);
    ledger_.free(t->charged);
    api.DeleteTextures(1, &t->name);
    pools.textures.erase(h);
    return {};
}

GLuint gl_device::sampler_for(const sampler_desc& s) {
    const auto key = std::make_pair(int(s.filter), s.repeat);
    if (auto it = pools.samplers.find(key); it != pools.samplers.end()) return it->second;
    GLuint sampler = 0;
    api.CreateSamplers(1, &sampler);
    const GLint mag = s.filter == texture_filter::nearest ? GL_NEAREST : GL_LINEAR;
    const GLint min = s.filter == texture_filter::nearest ? GL_NEAREST
                      : s.filter == texture_filter::linear ? GL_LINEAR
                                                           : GL_LINEAR_MIPMAP_LINEAR;
    api.SamplerParameteri(sampler, GL_TEXTURE_MAG_FILTER, mag);
    api.SamplerParameteri(sampler, GL_TEXTURE_MIN_FILTER, min);
    const GLint wrap = s.repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
    api.SamplerParameteri(sampler, GL_TEXTURE_WRAP_S, wrap);
    api.SamplerParameteri(sampler, GL_TEXTURE_WRAP_T, wrap);
    pools.samplers.emplace(key, sampler);
    return sampler;
}

result<gl_target> gl_device::make_target(const render_target_desc& d) {
    const extent2d size = target_extent(d, default_target_size());
    const std::uint32_t w = size.width, h = size.height;
    gl_target t;
    t.desc = d;
    t.width = w, t.height = h, t.format = d.color_format;
    const bool multisampled = d.samples > 1;
    // GL may give more samples than asked; Pace draws exactly the count asked, as Vulkan does,
    // so a count the format does not list is refused.
    if (multisampled) {
        GLint counts = 0;
        api.GetInternalformativ(GL_TEXTURE_2D_MULTISAMPLE, internal_format(d.color_format), GL_NUM_SAMPLE_COUNTS, 1, &counts);
        std::vector<GLint> listed(std::size_t(std::max(counts, 0)));
        if (counts > 0)
            api.GetInternalformativ(GL_TEXTURE_2D_MULTISAMPLE, internal_format(d.color_format), GL_SAMPLES, counts, listed.data());
        if (std::find(listed.begin(), listed.end(), GLint(d.samples)) == listed.end())
            return make_error(log_code::unsupported, "render target '" + d.name + "': " + device_.name + " cannot draw " +
                                                         std::to_string(d.samples) + " samples a pixel");
    }
    // Its textures and samples, charged before any is made.
    t.charged = target_bytes(d, size).total();
    const std::string what = "render target '" + d.name + "' (" + std::to_string(w) + "x" + std::to_string(h) + ", " +
                             std::to_string(d.samples) + " samples)";
    if (status s = ledger_.allocate(t.charged, what); !s) return s.err();
    api.CreateFramebuffers(1, &t.fbo);
    // A multisampled target draws into multisample textures (fixed sample positions, as
    // Vulkan's standard ones) and resolves into its colour texture, attached to resolve_fbo.
    auto multisample = [&](GLenum format, const std::string& what) {
        GLuint name = 0;
        api.CreateTextures(GL_TEXTURE_2D_MULTISAMPLE, 1, &name);
        api.TextureStorage2DMultisample(name, GLsizei(d.samples), format, GLsizei(w), GLsizei(h), GL_TRUE);
        label(GL_TEXTURE, name, d.name + what);
        return name;
    };
    gl_texture color{0, w, h, d.color_format, true};
    if (d.has_color) {
        api.CreateTextures(GL_TEXTURE_2D, 1, &color.name);
        api.TextureStorage2D(color.name, 1, internal_format(d.color_format), GLsizei(w), GLsizei(h));
        label(GL_TEXTURE, color.name, d.name + ".color");
        if (multisampled) {
            t.ms_color = multisample(internal_format(d.color_format), ".color_samples");
            api.NamedFramebufferTexture(t.fbo, GL_COLOR_ATTACHMENT0, t.ms_color, 0);
            api.CreateFramebuffers(1, &t.resolve_fbo);
            api.NamedFramebufferTexture(t.resolve_fbo, GL_COLOR_ATTACHMENT0, color.name, 0);
            label(GL_FRAMEBUFFER, t.resolve_fbo, d.name + ".resolve");
        } else {
            api.NamedFramebufferTexture(t.fbo, GL_COLOR_ATTACHMENT0, color.name, 0);
        }
    } else {
        // Depth only: no colour buffer to draw into or read from, or the framebuffer is incomplete.
        api.NamedFramebufferDrawBuffer(t.fbo, GL_NONE);
        api.NamedFramebufferReadBuffer(t.fbo, GL_NONE);
    }
    gl_texture depth{0, w, h, d.depth_format, true};
    // The depth attachment point of a depth format with stencil takes both.
    const GLenum depth_point = d.depth_format == texture_format::depth24_stencil8 ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT;
    if (d.has_depth && multisampled) {
        t.ms_depth = multisample(internal_format(d.depth_format), ".depth_samples");
        api.NamedFramebufferTexture(t.fbo, depth_point, t.ms_depth, 0);
        t.depth = t.ms_depth;
    } else if (d.has_depth) {
        api.CreateTextures(GL_TEXTURE_2D, 1, &depth.name);
        api.TextureStorage2D(depth.name, 1, internal_format(d.depth_format), GLsizei(w), GLsizei(h));
        label(GL_TEXTURE, depth.name, d.name + ".depth");
        api.NamedFramebufferTexture(t.fbo, depth_point, depth.name, 0);
        t.depth = depth.name;
    }
    label(GL_FRAMEBUFFER, t.fbo, d.name);
    const status memory = allocation_error(what);
    GLenum complete = api.CheckNamedFramebufferStatus(t.fbo, GL_FRAMEBUFFER);
    if (complete == GL_FRAMEBUFFER_COMPLETE && t.resolve_fbo)
        complete = api.CheckNamedFramebufferStatus(t.resolve_fbo, GL_FRAMEBUFFER);
    if (!memory || complete != GL_FRAMEBUFFER_COMPLETE) {
        free_framebuffers(t);
        if (color.name) api.DeleteTextures(1, &color.name);
        if (depth.name) api.DeleteTextures(1, &depth.name);
        ledger_.free(t.charged);
        if (!memory) return memory.err();
        return make_error(log_code::device_creation_failed,
                          "render target '" + d.name + "': framebuffer incomplete (" + std::to_string(complete) + ")");
    }
    if (color.name) t.color = pools.textures.insert(color);
    if (depth.name) t.depth_texture = pools.textures.insert(depth);
    return t;
}

void gl_device::free_framebuffers(gl_target& t) {
    for (GLuint* fb : {&t.fbo, &t.resolve_fbo})
        if (*fb) api.DeleteFramebuffers(1, fb), *fb = 0;
    for (GLuint* tex : {&t.ms_color, &t.ms_depth})
        if (*tex) api.DeleteTextures(1, tex), *tex = 0;
}

result<render_target_handle> gl_device::create_render_target(const render_target_desc& d) {
    if (status s = check_attachments(d); !s) return s.err();
    bind_context();
    auto t = make_target(d);
    if (!t) return t.err();
    return pools.targets.insert(*t);
}

status gl_device::rebuild_target(gl_target& t) {
    auto made = make_target(t.desc);
    if (!made) return made.err();
    gl_target n = *made;
    for (auto [keep, fresh] : {std::pair{t.color, n.color}, std::pair{t.depth_texture, n.depth_texture}}) {
        gl_texture* old = pools.textures.get(keep);
        if (!old) continue;
        api.DeleteTextures(1, &old->name);
        *old = *pools.textures.get(fresh);
        pools.textures.erase(fresh);
    }
    n.color = t.color;
    n.depth_texture = t.depth_texture;
    free_framebuffers(t);
    ledger_.free(t.charged);
    t = n;
    return {};
}

status gl_device::resize(std::uint32_t width, std::uint32_t height) {
    if (width == 0 || height == 0)
        return make_error(log_code::invalid_argument,
                          "gl: resize to " + std::to_string(width) + "x" + std::to_string(height) + ": a side is 0");
    if (frames.state.open) return make_error(log_code::invalid_argument, "gl: resize inside a frame; resize between frames");
    bind_context();
    api.Finish();  // nothing in flight may still draw into a target about to go
    pools.default_target.desc.width = width;
    pools.default_target.desc.height = height;
    if (status s = rebuild_target(pools.default_target); !s) return s;
    status first;
    pools.targets.for_each([&](render_target_handle, gl_target& t) {
        if (t.desc.scale > 0.0f)
            if (status s = rebuild_target(t); !s && first.ok()) first = s;
    });
    context_->resize(width, height);
    return first;
}

const gl_target* gl_device::target_of(render_target_handle h) { return h.valid() ? pools.targets.get(h) : &pools.default_target; }

result<texture_handle> gl_device::target_texture(render_target_handle h) {
    const gl_target* t = h.valid() ? pools.targets.get(h) : &pools.default_target;
    if (!t) return not_live(pools.targets.state(h), "render target", h);
    return t->color;
}

result<texture_handle> gl_device::target_depth_texture(render_target_handle h) {
    const gl_target* t = h.valid() ? pools.targets.get(h) : &pools.default_target;
    if (!t) return not_live(pools.targets.state(h), "render target", h);
    return t->depth_texture;
}

status gl_device::destroy(render_target_handle h) {
    bind_context();
    gl_target* t = pools.targets.get(h);
    if (!t) return not_live(pools.targets.state(h), "render target", h);
    ledger_.free(t->charged);
    free_framebuffers(*t);
    for (texture_handle owned : {t->color, t->depth_texture})
        if (gl_texture* c = pools.textures.get(owned)) {
            api.DeleteTextures(1, &c->name);
            pools.textures.erase(owned);
        }
    pools.targets.erase(h);
    return {};
}

result<parameter_block_handle> gl_device::create_parameter_block(const parameter_block_desc& d) {
    bind_context();
    gl_parameters p;
    if (!d.constants.empty()) {
        p.constants = pool_->allocate(d.constants.size());
        api.NamedBufferSubData(p.constants.buffer, GLintptr(p.constants.offset), GLsizeiptr(d.constants.size()),
                               d.constants.data());
        p.constants_size = d.constants.size();
    }
    p.textures = d.textures;
    return pools.parameters.insert(std::move(p));
}

status gl_device::destroy(parameter_block_handle h) {
    bind_context();
    gl_parameters* p = pools.parameters.get(h);
    if (!p) return not_live(pools.parameters.state(h), "parameter block", h);
    if (p->constants.buffer) pool_->free(p->constants);
    pools.parameters.erase(h);
    return {};
}

}  // namespace pace::gl
