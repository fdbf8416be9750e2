// The GL baselines, through the GL backend's public entry-point loader and context providers.
#include <vector>

#include "baseline.hpp"

#include "pace/gl/gl_api.hpp"
#include "pace/gl/gl_context.hpp"
#include "pace/scenes/pacemark_scene.hpp"

namespace pace::baselines {

namespace {

// The baselines' own shaders: the ideal one reads the instance matrix as attributes 4..7 with a
// divisor; the naive one takes the model matrix as a uniform set before every draw.
constexpr const char* ideal_vs = R"(#version 450
layout(location = 0) in vec3 position;
layout(location = 4) in mat4 model;
layout(location = 0) uniform mat4 view_projection;
void main() { gl_Position = view_projection * model * vec4(position, 1.0); })";
constexpr const char* naive_vs = R"(#version 450
layout(location = 0) in vec3 position;
layout(location = 0) uniform mat4 view_projection;
layout(location = 1) uniform mat4 model;
void main() { gl_Position = view_projection * model * vec4(position, 1.0); })";
constexpr const char* fs = R"(#version 450
layout(location = 2) uniform vec4 color;
layout(location = 0) out vec4 frag_color;
void main() { frag_color = color; })";

void APIENTRY count_errors(GLenum, GLenum type, GLuint, GLenum, GLsizei, const GLchar*, const void* user) {
    if (type == GL_DEBUG_TYPE_ERROR) ++*static_cast<std::uint64_t*>(const_cast<void*>(user));
}

class gl_baseline final : public baseline {
public:
    gl_baseline(mode m, const config& c) : mode_(m), config_(c), crowd_(c.instances, c.width, c.height) {}
    ~gl_baseline() override {
        if (!ctx_) return;
        ctx_->make_current();
        gl_.DeleteBuffers(1, &vbo_);
        gl_.DeleteBuffers(1, &ibo_);
        gl_.DeleteBuffers(1, &instances_);
        gl_.DeleteVertexArrays(1, &vao_);
        gl_.DeleteProgram(program_);
        gl_.DeleteFramebuffers(1, &fbo_);
        gl_.DeleteTextures(2, textures_);
    }

    status init() {
        if (!config_.context.empty() && config_.context != "osmesa" && config_.context != "egl" && config_.context != "zink")
            return make_error(log_code::invalid_argument, "gl baseline: unknown context '" + config_.context +
                                                              "'; available: osmesa (default), egl, zink");
        const gl::context_request request{config_.width, config_.height, false};
        auto ctx = config_.context == "egl"    ? gl::make_egl_context(request)
                   : config_.context == "zink" ? gl::make_zink_context(request)
                                               : gl::make_osmesa_context(request);
        if (!ctx) return ctx.err();
        ctx_ = std::move(*ctx);
        if (status s = gl_.load([this](const char* n) { return ctx_->get_proc(n); }); !s) return s;
        gl_.Enable(GL_DEBUG_OUTPUT);
        gl_.DebugMessageCallback(count_errors, &errors_);
        gl_.ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
        gl_.Disable(GL_DITHER);
        gl_.Enable(GL_DEPTH_TEST);
        gl_.DepthFunc(GL_LESS);
        gl_.Enable(GL_CULL_FACE);
        gl_.CullFace(GL_BACK);

        gl_.CreateTextures(GL_TEXTURE_2D, 2, textures_);
        gl_.TextureStorage2D(textures_[0], 1, GL_RGBA8, GLsizei(config_.width), GLsizei(config_.height));
        gl_.TextureStorage2D(textures_[1], 1, GL_DEPTH_COMPONENT32F, GLsizei(config_.width), GLsizei(config_.height));
        gl_.CreateFramebuffers(1, &fbo_);
        gl_.NamedFramebufferTexture(fbo_, GL_COLOR_ATTACHMENT0, textures_[0], 0);
        gl_.NamedFramebufferTexture(fbo_, GL_DEPTH_ATTACHMENT, textures_[1], 0);
        gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
        gl_.Viewport(0, 0, GLsizei(config_.width), GLsizei(config_.height));

        const mesh_data box = pacemark::make_box();
        gl_.CreateBuffers(1, &vbo_);
        gl_.NamedBufferStorage(vbo_, GLsizeiptr(box.positions.size() * sizeof(glm::vec3)), box.positions.data(), 0);
        gl_.CreateBuffers(1, &ibo_);
        gl_.NamedBufferStorage(ibo_, GLsizeiptr(box.indices.size() * 4), box.indices.data(), 0);
        gl_.CreateVertexArrays(1, &vao_);
        gl_.EnableVertexArrayAttrib(vao_, 0);
        gl_.VertexArrayAttribFormat(vao_, 0, 3, GL_FLOAT, GL_FALSE, 0);
        gl_.VertexArrayAttribBinding(vao_, 0, 0);
        gl_.VertexArrayVertexBuffer(vao_, 0, vbo_, 0, sizeof(glm::vec3));
        gl_.VertexArrayElementBuffer(vao_, ibo_);
        if (mode_ == mode::ideal) {
            for (GLuint c = 0; c < 4; ++c) {
                gl_.EnableVertexArrayAttrib(vao_, 4 + c);
                gl_.VertexArrayAttribFormat(vao_, 4 + c, 4, GL_FLOAT, GL_FALSE, c * 16);
                gl_.VertexArrayAttribBinding(vao_, 4 + c, 1);
            }
            gl_.VertexArrayBindingDivisor(vao_, 1, 1);
            gl_.CreateBuffers(1, &instances_);
            gl_.NamedBufferStorage(instances_, GLsizeiptr(sizeof(glm::mat4) * config_.instances), nullptr,
                                   GL_DYNAMIC_STORAGE_BIT);
            gl_.VertexArrayVertexBuffer(vao_, 1, instances_, 0, sizeof(glm::mat4));
        }
        gl_.BindVertexArray(vao_);
        if (status s = build_program(); !s) return s;

        return {};
    }

    status render(std::uint64_t frame) override {
        ctx_->make_current();
        visible_ = &crowd_.cull(frame);
        const float clear[4] = {0.1f, 0.1f, 0.1f, 1.0f};
        const float depth = 1.0f;
        gl_.ClearNamedFramebufferfv(fbo_, GL_COLOR, 0, clear);
        gl_.ClearNamedFramebufferfv(fbo_, GL_DEPTH, 0, &depth);
        const glm::mat4& vp = crowd_.view_projection();
        gl_.ProgramUniformMatrix4fv(program_, 0, 1, GL_FALSE, glm::value_ptr(vp));
        draws_ = 0;
        const auto n = GLsizei(visible_->size());
        if (mode_ == mode::ideal) {
            if (n) gl_.NamedBufferSubData(instances_, 0, GLsizeiptr(sizeof(glm::mat4) * visible_->size()), visible_->data());
            for (std::uint32_t face = 0; face < 6; ++face) {
                gl_.ProgramUniform4fv(program_, 2, 1, glm::value_ptr(pacemark::face_color(face)));
                gl_.DrawElementsInstanced(GL_TRIANGLES, 6, GL_UNSIGNED_INT, reinterpret_cast<const void*>(face * 24u), n);
                ++draws_;
            }
        } else {
            for (const glm::mat4& m : *visible_) {
                gl_.ProgramUniformMatrix4fv(program_, 1, 1, GL_FALSE, glm::value_ptr(m));
                for (std::uint32_t face = 0; face < 6; ++face) {
                    gl_.ProgramUniform4fv(program_, 2, 1, glm::value_ptr(pacemark::face_color(face)));
                    gl_.DrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_INT, reinterpret_cast<const void*>(face * 24u));
                    ++draws_;
                }
            }
        }
        gl_.Finish();
        return {};
    }

    result<image_rgba8> read_pixels() override {
        ctx_->make_current();
        image_rgba8 img{config_.width, config_.height, std::vector<std::uint8_t>(std::size_t(config_.width) * config_.height * 4)};
        gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
        gl_.ReadPixels(0, 0, GLsizei(config_.width), GLsizei(config_.height), GL_RGBA, GL_UNSIGNED_BYTE, img.pixels.data());
        return img;
    }
    std::uint32_t visible_instances() const override { return visible_ ? std::uint32_t(visible_->size()) : 0; }
    std::uint32_t draw_calls() const override { return draws_; }
    std::uint64_t api_errors() const override { return errors_; }

private:
    status build_program() {
        const char* sources[2] = {mode_ == mode::ideal ? ideal_vs : naive_vs, fs};
        const GLenum kinds[2] = {GL_VERTEX_SHADER, GL_FRAGMENT_SHADER};
        program_ = gl_.CreateProgram();
        for (int i = 0; i < 2; ++i) {
            const GLuint s = gl_.CreateShader(kinds[i]);
            gl_.ShaderSource(s, 1, &sources[i], nullptr);
            gl_.CompileShader(s);
            GLint ok = 0;
            gl_.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
            if (!ok) return make_error(log_code::parse_error, "baseline shader failed to compile");
            gl_.AttachShader(program_, s);
            gl_.DeleteShader(s);
        }
        gl_.LinkProgram(program_);
        GLint linked = 0;
        gl_.GetProgramiv(program_, GL_LINK_STATUS, &linked);
        if (!linked) return make_error(log_code::parse_error, "baseline program failed to link");
        gl_.UseProgram(program_);  // bound once, for the whole run
        return {};
    }

    mode mode_;
    config config_;
    crowd crowd_;
    std::unique_ptr<gl::gl_context> ctx_;
    gl::gl_api gl_;
    GLuint vbo_ = 0, ibo_ = 0, instances_ = 0, vao_ = 0, program_ = 0, fbo_ = 0;
    GLuint textures_[2] = {0, 0};
    const std::vector<glm::mat4>* visible_ = nullptr;
    std::uint32_t draws_ = 0;
    std::uint64_t errors_ = 0;
};

}  // namespace

result<std::unique_ptr<baseline>> make_gl_baseline(mode m, const config& c) {
    auto b = std::make_unique<gl_baseline>(m, c);
    if (status s = b->init(); !s) return s.err();
    return std::unique_ptr<baseline>(std::move(b));
}

}  // namespace pace::baselines
