#include "gl_device.hpp"

#include "pace/device/rasterizer_memory.hpp"
#include "pace/gl/gl_backend.hpp"

namespace pace::gl {

namespace {

void APIENTRY debug_callback(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei, const GLchar* message,
                               const void* user) {
    static_cast<gl_device*>(const_cast<void*>(user))->on_debug_message(source, type, id, severity, message);
}

}  // namespace

gl_device::gl_device(std::unique_ptr<gl_context> context, const backend_options& options)
    : context_(std::move(context)), options_(options), ledger_("gl", options) {}

result<std::unique_ptr<backend>> gl_device::create(const backend_options& options) {
    if (!options.device.empty())
        return make_error(log_code::invalid_argument, "gl: takes no device (got '" + options.device +
                                                          "'); its context picks the device: osmesa, egl, zink, glfw or current");
    const std::string ctx_name = options.context.empty() ? "osmesa" : options.context;
    const context_request request{options.width, options.height, options.validation};
    result<std::unique_ptr<gl_context>> ctx = make_error(log_code::invalid_argument, "");
    bool known = false;
    std::string names;
    for (const context_kind& k : context_kinds()) {
        names += (names.empty() ? "" : ", ") + std::string(k.name);
        if (k.name == ctx_name) {
            known = true;
            ctx = k.make(request);
        }
    }
    if (!known)
        return make_error(log_code::invalid_argument, "gl: unknown context '" + ctx_name + "'; available: " + names);
    if (!ctx) return ctx.err();
    return create_on(std::move(*ctx), options);
}

result<std::unique_ptr<backend>> gl_device::create_on(std::unique_ptr<gl_context> context, const backend_options& options) {
    std::unique_ptr<gl_device> d(new gl_device(std::move(context), options));
    if (status s = d->init(); !s) return s.err();
    return std::unique_ptr<backend>(std::move(d));
}

status gl_device::init() {
    if (status s = api.load([this](const char* n) { return context_->get_proc(n); }); !s) return s;
    const char* version = reinterpret_cast<const char*>(api.GetString(GL_VERSION));
    const char* renderer = reinterpret_cast<const char*>(api.GetString(GL_RENDERER));
    int major = 0, minor = 0;
    parse_gl_version(version, major, minor);
    if (major * 10 + minor < required_major * 10 + required_minor)
        return make_error(log_code::device_creation_failed, std::string(context_->name()) +
                                                                ": OpenGL 4.5 core profile requested; got " +
                                                                (version ? version : "no version string"));
    device_ = {renderer ? renderer : "unknown renderer", std::string("OpenGL ") + (version ? version : "")};
    if (options_.keep_rasterizer_memory) (void)keep_rasterizer_memory(device_.name);

    api.Enable(GL_DEBUG_OUTPUT);
    if (options_.validation) api.Enable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    api.DebugMessageCallback(debug_callback, this);
    api.DebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);

    // The conventions that make GL and Vulkan images agree (docs/design.md).
    api.ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    api.Disable(GL_DITHER);
    api.Enable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    api.ProvokingVertex(GL_FIRST_VERTEX_CONVENTION);
    api.FrontFace(GL_CCW);
    api.PixelStorei(GL_PACK_ALIGNMENT, 1);
    api.PixelStorei(GL_UNPACK_ALIGNMENT, 1);

    api.GetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &caps.ubo_alignment);
    GLint storage_alignment = 0;
    api.GetIntegerv(GL_SHADER_STORAGE_BUFFER_OFFSET_ALIGNMENT, &storage_alignment);
    if (storage_alignment > GLint(storage_offset_alignment))
        return make_error(log_code::device_creation_failed, std::string(context_->name()) + ": storage buffer offsets align to " +
                                                                std::to_string(storage_alignment) + " bytes; Pace binds at " +
                                                                std::to_string(storage_offset_alignment));
    GLint extensions = 0;
    api.GetIntegerv(GL_NUM_EXTENSIONS, &extensions);
    caps.indirect_count = major * 10 + minor >= 46;
    for (GLint i = 0; i < extensions && !caps.indirect_count; ++i)
        if (const GLubyte* e = api.GetStringi(GL_EXTENSIONS, GLuint(i)))
            caps.indirect_count = std::string_view(reinterpret_cast<const char*>(e)) == "GL_ARB_indirect_parameters";
    pool_ = std::make_unique<gl_memory_manager>(api, std::max<std::uint64_t>(256, std::uint64_t(caps.ubo_alignment)));

    api.CreateBuffers(1, &frames.constants_ring);
    const GLbitfield ring_flags = GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
    api.NamedBufferStorage(frames.constants_ring, GLsizeiptr(frames.constants_slot_size * frames_in_flight), nullptr, ring_flags);
    frames.constants_mapped = static_cast<std::byte*>(
        api.MapNamedBufferRange(frames.constants_ring, 0, GLsizeiptr(frames.constants_slot_size * frames_in_flight), ring_flags));
    label(GL_BUFFER, frames.constants_ring, "pace.pass_constants");

    auto t = make_target({.name = "pace.default_target", .width = options_.width, .height = options_.height});
    if (!t) return t.err();
    pools.default_target = *t;
    if (stats.backend.errors != 0)
        return make_error(log_code::device_creation_failed, "gl: errors while setting up the device (see log)");
    return {};
}

gl_device::~gl_device() {
    bind_context();
    (void)finish();
    for (GLsync& f : frames.fences)
        if (f) api.DeleteSync(f);
    for (auto& [k, p] : pipes.linked) api.DeleteProgram(p);
    for (auto& [k, v] : pipes.vaos) api.DeleteVertexArrays(1, &v);
    for (auto& [k, s] : pools.samplers) api.DeleteSamplers(1, &s);
    std::vector<render_target_handle> targets;
    pools.targets.for_each([&](render_target_handle h, gl_target&) { targets.push_back(h); });
    for (render_target_handle h : targets) (void)destroy(h);
    pools.textures.for_each([&](texture_handle, gl_texture& t) { api.DeleteTextures(1, &t.name); });
    pools.buffers.for_each([&](buffer_handle, gl_buffer& b) {
        if (!b.pooled) api.DeleteBuffers(1, &b.storage.buffer);
    });
    for (gl_frames::timer_frame& f : frames.timers)
        for (auto& [name, q] : f.passes) api.DeleteQueries(2, q.data());
    if (!frames.free_queries.empty()) api.DeleteQueries(GLsizei(frames.free_queries.size()), frames.free_queries.data());
    api.DeleteFramebuffers(1, &pools.default_target.fbo);
    // The default target's textures went with the texture pool above.
    api.DeleteBuffers(1, &frames.constants_ring);
    pool_.reset();
}

void gl_device::bind_context() {
    // Another context may have been made current behind our back (raw GL in the same thread),
    // so ask the provider each time; OSMesa and EGL make this cheap when nothing changes.
    context_->make_current();
}

void gl_device::label(GLenum kind, GLuint name, const std::string& text) {
    if (!text.empty()) api.ObjectLabel(kind, name, GLsizei(text.size()), text.c_str());
}

error gl_device::report(error e) {
    ++stats.backend.errors;
    log(log_level::error, e.code, "gl: " + e.message);
    return e;
}

void gl_device::on_debug_message(GLenum, GLenum type, GLuint id, GLenum severity, const char* message) {
    if (type == GL_DEBUG_TYPE_PUSH_GROUP || type == GL_DEBUG_TYPE_POP_GROUP) return;
    const std::string text = "gl debug [" + std::to_string(id) + "]: " + (message ? message : "");
    if (type == GL_DEBUG_TYPE_ERROR) {
        ++stats.backend.errors;
        log(log_level::error, log_code::backend_message, text);
    } else if (severity == GL_DEBUG_SEVERITY_HIGH || severity == GL_DEBUG_SEVERITY_MEDIUM) {
        log(log_level::warning, log_code::backend_message, text);
    } else {
        log(log_level::debug, log_code::backend_message, text);
    }
}

backend_counters gl_device::counters() const {
    backend_counters c = stats.backend;
    return c;
}

std::vector<named_count> gl_device::details() const {
    // Rings are persistently mapped and fenced rather than orphaned: ring_stalls counts the
    // frames that waited for the GPU to free a region.
    // State changes by kind are the GL calls of each kind actually issued (after the cache).
    return {{"gl_calls", api.calls},
            {"gl_draws", api.nDrawElementsInstancedBaseVertexBaseInstance},
            {"state.program", api.nUseProgram},
            {"state.vertex_array", api.nBindVertexArray},
            {"state.vertex_buffer", api.nVertexArrayVertexBuffer + api.nVertexArrayElementBuffer},
            {"state.uniform_buffer", api.nBindBufferRange - stats.gl.storage_binds},
            {"state.storage_buffer", stats.gl.storage_binds},
            {"state.texture", api.nBindTextureUnit + api.nBindSampler},
            {"state.framebuffer", api.nBindFramebuffer},
            {"state.fixed_function", api.nEnable + api.nDisable + api.nCullFace + api.nDepthFunc + api.nDepthMask +
                                         api.nBlendFuncSeparate + api.nColorMask + api.nViewport + api.nScissor},
            {"buffer_uploads", api.nNamedBufferSubData},
            {"state_calls_skipped", stats.gl.redundant_skipped},
            {"ring_stalls", stats.gl.ring_stalls},
            {"dispatches", stats.gl.dispatches},
            {"indirect_draw_commands", stats.gl.indirect_draws}};
}

status gl_device::allocation_error(const std::string& what) {
    status out;
    for (GLenum e = api.GetError(); e != GL_NO_ERROR; e = api.GetError()) {
        if (e == GL_OUT_OF_MEMORY && out.ok()) out = make_error(log_code::device_creation_failed, what + ": GL_OUT_OF_MEMORY");
        else if (e != GL_OUT_OF_MEMORY) report(make_error(log_code::backend_message, what + ": glGetError " + std::to_string(e)));
    }
    return out;
}

status gl_device::finish() {
    bind_context();
    api.Finish();
    // Errors the debug callback did not see (it always should) still count.
    for (GLenum e = api.GetError(); e != GL_NO_ERROR; e = api.GetError())
        report(make_error(log_code::backend_message, "glGetError " + std::to_string(e)));
    return {};
}

status gl_device::read_pixels_into(render_target_handle target, image_rgba8& into) {
    bind_context();
    const gl_target* t = target.valid() ? target_of(target) : &pools.default_target;
    if (!t) return make_error(pools.targets.state(target) == handle_state::stale ? log_code::stale_handle : log_code::invalid_handle,
                              "read_pixels: render target handle is not live");
    if (!t->color.valid()) return make_error(log_code::invalid_argument, "read_pixels: the target is depth-only");
    into.width = t->width, into.height = t->height;
    into.pixels.resize(std::size_t(t->width) * t->height * 4);
    api.BindFramebuffer(GL_READ_FRAMEBUFFER, t->read_fbo());
    api.NamedFramebufferReadBuffer(t->read_fbo(), GL_COLOR_ATTACHMENT0);
    // Rows come back bottom row first: Pace's memory order (clip-space y = -1 at row 0).
    api.ReadPixels(0, 0, GLsizei(t->width), GLsizei(t->height), GL_RGBA, GL_UNSIGNED_BYTE, into.pixels.data());
    api.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    return {};
}

std::vector<std::string> probe_contexts() {
    std::vector<std::string> lines;
    for (const context_kind& k : context_kinds()) {
        backend_options o{.width = 16, .height = 16, .context = std::string(k.name)};
        auto b = gl_device::create(o);
        lines.push_back("context " + std::string(k.name) + ": " + std::string(k.description) + " — " +
                        (b ? "works: " + (*b)->device().name + ", " + (*b)->device().version
                           : "unavailable: " + b.err().message));
    }
    return lines;
}

void* glfw_window(backend& b) {
    auto* d = dynamic_cast<gl_device*>(&innermost(b));
    return d ? d->context().native_window() : nullptr;
}

void register_gl_backend() {
    register_backend({"gl", "OpenGL 4.5 core (contexts: osmesa, egl, zink, glfw, current)",
                      [](const backend_options& o) { return gl_device::create(o); }, probe_contexts,
                      [](const backend_options& o) { return o.context == "glfw"; }});
}

result<std::unique_ptr<backend>> make_gl_backend(const backend_options& options) { return gl_device::create(options); }

result<std::unique_ptr<backend>> make_gl_backend_on_current_context(const backend_options& options, gl_proc_loader get_proc) {
    backend_options o = options;
    o.context = "current";
    auto ctx = make_current_context({o.width, o.height, o.validation}, get_proc);
    if (!ctx) return ctx.err();
    return gl_device::create_on(std::move(*ctx), o);
}

extent2d gl_device::default_target_size() const { return {pools.default_target.width, pools.default_target.height}; }
std::vector<gpu_pass_time> gl_device::gpu_times() { return frames.latest_times; }

}  // namespace pace::gl
