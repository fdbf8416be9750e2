#include "gl_device.hpp"

#include "pace/gl/gl_backend.hpp"

namespace pace::gl {

namespace {

void APIENTRY debug_callback(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei, const GLchar* message,
                               const void* user) {
    static_cast<gl_device*>(const_cast<void*>(user))->on_debug_message(source, type, id, severity, message);
}

}  // namespace

gl_device::gl_device(std::unique_ptr<gl_context> context, const backend_options& options)
    : context_(std::move(context)), options_(options) {}

result<std::unique_ptr<backend>> gl_device::create(const backend_options& options) {
    if (!options.device.empty())
        return make_error(log_code::invalid_argument, "gl: takes no device (got '" + options.device +
                                                          "'); its context picks the device: osmesa, egl, glfw or current");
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
    if (status s = gl_.load([this](const char* n) { return context_->get_proc(n); }); !s) return s;
    const char* version = reinterpret_cast<const char*>(gl_.GetString(GL_VERSION));
    const char* renderer = reinterpret_cast<const char*>(gl_.GetString(GL_RENDERER));
    int major = 0, minor = 0;
    parse_gl_version(version, major, minor);
    if (major * 10 + minor < required_major * 10 + required_minor)
        return make_error(log_code::device_creation_failed, std::string(context_->name()) +
                                                                ": OpenGL 4.5 core profile requested; got " +
                                                                (version ? version : "no version string"));
    device_ = {renderer ? renderer : "unknown renderer", std::string("OpenGL ") + (version ? version : "")};

    gl_.Enable(GL_DEBUG_OUTPUT);
    if (options_.validation) gl_.Enable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    gl_.DebugMessageCallback(debug_callback, this);
    gl_.DebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);

    // The conventions that make GL and Vulkan images agree (docs/design.md).
    gl_.ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    gl_.Disable(GL_DITHER);
    gl_.Enable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    gl_.ProvokingVertex(GL_FIRST_VERTEX_CONVENTION);
    gl_.FrontFace(GL_CCW);
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);

    gl_.GetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &ubo_alignment_);
    GLint storage_alignment = 0;
    gl_.GetIntegerv(GL_SHADER_STORAGE_BUFFER_OFFSET_ALIGNMENT, &storage_alignment);
    if (storage_alignment > GLint(storage_offset_alignment))
        return make_error(log_code::device_creation_failed, std::string(context_->name()) + ": storage buffer offsets align to " +
                                                                std::to_string(storage_alignment) + " bytes; Pace binds at " +
                                                                std::to_string(storage_offset_alignment));
    GLint extensions = 0;
    gl_.GetIntegerv(GL_NUM_EXTENSIONS, &extensions);
    indirect_count_ = major * 10 + minor >= 46;
    for (GLint i = 0; i < extensions && !indirect_count_; ++i)
        if (const GLubyte* e = gl_.GetStringi(GL_EXTENSIONS, GLuint(i)))
            indirect_count_ = std::string_view(reinterpret_cast<const char*>(e)) == "GL_ARB_indirect_parameters";
    pool_ = std::make_unique<gl_memory_manager>(gl_, std::max<std::uint64_t>(256, std::uint64_t(ubo_alignment_)));

    gl_.CreateBuffers(1, &constants_ring_);
    const GLbitfield ring_flags = GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
    gl_.NamedBufferStorage(constants_ring_, GLsizeiptr(constants_slot_size_ * frames_in_flight), nullptr, ring_flags);
    constants_mapped_ = static_cast<std::byte*>(
        gl_.MapNamedBufferRange(constants_ring_, 0, GLsizeiptr(constants_slot_size_ * frames_in_flight), ring_flags));
    label(GL_BUFFER, constants_ring_, "pace.pass_constants");

    auto t = make_target({.name = "pace.default_target", .width = options_.width, .height = options_.height});
    if (!t) return t.err();
    default_target_ = *t;
    if (counters_.errors != 0)
        return make_error(log_code::device_creation_failed, "gl: errors while setting up the device (see log)");
    return {};
}

gl_device::~gl_device() {
    bind_context();
    (void)finish();
    for (GLsync& f : fences_)
        if (f) gl_.DeleteSync(f);
    for (auto& [k, p] : programs_) gl_.DeleteProgram(p);
    for (auto& [k, v] : vaos_) gl_.DeleteVertexArrays(1, &v);
    for (auto& [k, s] : samplers_) gl_.DeleteSamplers(1, &s);
    std::vector<render_target_handle> targets;
    targets_.for_each([&](render_target_handle h, gl_target&) { targets.push_back(h); });
    for (render_target_handle h : targets) (void)destroy(h);
    textures_.for_each([&](texture_handle, gl_texture& t) { gl_.DeleteTextures(1, &t.name); });
    buffers_.for_each([&](buffer_handle, gl_buffer& b) {
        if (!b.pooled) gl_.DeleteBuffers(1, &b.storage.buffer);
    });
    for (timer_frame& f : timers_)
        for (auto& [name, q] : f.passes) gl_.DeleteQueries(2, q.data());
    if (!free_queries_.empty()) gl_.DeleteQueries(GLsizei(free_queries_.size()), free_queries_.data());
    gl_.DeleteFramebuffers(1, &default_target_.fbo);
    // The default target's textures went with the texture pool above.
    gl_.DeleteBuffers(1, &constants_ring_);
    pool_.reset();
}

void gl_device::bind_context() {
    // Another context may have been made current behind our back (raw GL in the same thread),
    // so ask the provider each time; OSMesa and EGL make this cheap when nothing changes.
    context_->make_current();
}

void gl_device::label(GLenum kind, GLuint name, const std::string& text) {
    if (!text.empty()) gl_.ObjectLabel(kind, name, GLsizei(text.size()), text.c_str());
}

error gl_device::report(error e) {
    ++counters_.errors;
    log(log_level::error, e.code, "gl: " + e.message);
    return e;
}

void gl_device::on_debug_message(GLenum, GLenum type, GLuint id, GLenum severity, const char* message) {
    if (type == GL_DEBUG_TYPE_PUSH_GROUP || type == GL_DEBUG_TYPE_POP_GROUP) return;
    const std::string text = "gl debug [" + std::to_string(id) + "]: " + (message ? message : "");
    if (type == GL_DEBUG_TYPE_ERROR) {
        ++counters_.errors;
        log(log_level::error, log_code::backend_message, text);
    } else if (severity == GL_DEBUG_SEVERITY_HIGH || severity == GL_DEBUG_SEVERITY_MEDIUM) {
        log(log_level::warning, log_code::backend_message, text);
    } else {
        log(log_level::debug, log_code::backend_message, text);
    }
}

backend_counters gl_device::counters() const {
    backend_counters c = counters_;
    return c;
}

std::vector<named_count> gl_device::details() const {
    // Rings are persistently mapped and fenced rather than orphaned: ring_stalls counts the
    // frames that waited for the GPU to free a region.
    // State changes by kind are the GL calls of each kind actually issued (after the cache).
    return {{"gl_calls", gl_.calls},
            {"gl_draws", gl_.nDrawElementsInstancedBaseVertexBaseInstance},
            {"state.program", gl_.nUseProgram},
            {"state.vertex_array", gl_.nBindVertexArray},
            {"state.vertex_buffer", gl_.nVertexArrayVertexBuffer + gl_.nVertexArrayElementBuffer},
            {"state.uniform_buffer", gl_.nBindBufferRange - gl_stats_.storage_binds},
            {"state.storage_buffer", gl_stats_.storage_binds},
            {"state.texture", gl_.nBindTextureUnit + gl_.nBindSampler},
            {"state.framebuffer", gl_.nBindFramebuffer},
            {"state.fixed_function", gl_.nEnable + gl_.nDisable + gl_.nCullFace + gl_.nDepthFunc + gl_.nDepthMask +
                                         gl_.nBlendFuncSeparate + gl_.nColorMask + gl_.nViewport + gl_.nScissor},
            {"buffer_uploads", gl_.nNamedBufferSubData},
            {"state_calls_skipped", gl_stats_.redundant_skipped},
            {"ring_stalls", gl_stats_.ring_stalls},
            {"dispatches", gl_stats_.dispatches},
            {"indirect_draw_commands", gl_stats_.indirect_draws}};
}

status gl_device::finish() {
    bind_context();
    gl_.Finish();
    // Errors the debug callback did not see (it always should) still count.
    for (GLenum e = gl_.GetError(); e != GL_NO_ERROR; e = gl_.GetError())
        report(make_error(log_code::backend_message, "glGetError " + std::to_string(e)));
    return {};
}

status gl_device::read_pixels_into(render_target_handle target, image_rgba8& into) {
    bind_context();
    const gl_target* t = target.valid() ? target_of(target) : &default_target_;
    if (!t) return make_error(targets_.state(target) == handle_state::stale ? log_code::stale_handle : log_code::invalid_handle,
                              "read_pixels: render target handle is not live");
    if (!t->color.valid()) return make_error(log_code::invalid_argument, "read_pixels: the target is depth-only");
    into.width = t->width, into.height = t->height;
    into.pixels.resize(std::size_t(t->width) * t->height * 4);
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, t->read_fbo());
    gl_.NamedFramebufferReadBuffer(t->read_fbo(), GL_COLOR_ATTACHMENT0);
    // Rows come back bottom row first: Pace's memory order (clip-space y = -1 at row 0).
    gl_.ReadPixels(0, 0, GLsizei(t->width), GLsizei(t->height), GL_RGBA, GL_UNSIGNED_BYTE, into.pixels.data());
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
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
    register_backend({"gl", "OpenGL 4.5 core (contexts: osmesa, egl, glfw, current)",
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

extent2d gl_device::default_target_size() const { return {default_target_.width, default_target_.height}; }
std::vector<gpu_pass_time> gl_device::gpu_times() { return latest_times_; }

}  // namespace pace::gl
