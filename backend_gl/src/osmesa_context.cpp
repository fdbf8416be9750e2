// OSMesa: Mesa's off-screen GL, no display needed. Pace renders into its own FBOs, so the
// OSMesa colour buffer is only there because MakeCurrent wants one.
#include <GL/osmesa.h>

#include <vector>

#include "pace/gl/gl_context.hpp"

namespace pace::gl {

namespace {

class osmesa_context final : public gl_context {
public:
    osmesa_context(OSMesaContext ctx, std::uint32_t w, std::uint32_t h)
        : ctx_(ctx), w_(w), h_(h), buffer_(std::size_t(w) * h * 4) {}
    ~osmesa_context() override { OSMesaDestroyContext(ctx_); }

    std::string_view name() const override { return "osmesa"; }
    void* get_proc(const char* name) const override { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }
    bool make_current() override {
        return OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, GLsizei(w_), GLsizei(h_)) != 0;
    }

private:
    OSMesaContext ctx_;
    std::uint32_t w_, h_;
    std::vector<unsigned char> buffer_;
};

// What a plain context reports, for the message when a 4.5 core one cannot be had.
std::string offered_version() {
    OSMesaContext any = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!any) return "no context at all";
    unsigned char pixel[4];
    std::string v = "an unknown version";
    if (OSMesaMakeCurrent(any, pixel, GL_UNSIGNED_BYTE, 1, 1)) {
        auto get_string = reinterpret_cast<const GLubyte* (*)(GLenum)>(OSMesaGetProcAddress("glGetString"));
        if (const GLubyte* s = get_string ? get_string(GL_VERSION) : nullptr) v = reinterpret_cast<const char*>(s);
    }
    OSMesaDestroyContext(any);
    return v;
}

}  // namespace

result<std::unique_ptr<gl_context>> make_osmesa_context(const context_request& r) {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, required_major, OSMESA_CONTEXT_MINOR_VERSION,
                           required_minor, 0};
    OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx)
        return make_error(log_code::device_creation_failed,
                          "osmesa: OpenGL 4.5 core profile requested; OSMesa offers " + offered_version());
    auto c = std::make_unique<osmesa_context>(ctx, std::max(r.width, 1u), std::max(r.height, 1u));
    if (!c->make_current()) return make_error(log_code::device_creation_failed, "osmesa: OSMesaMakeCurrent failed");
    return std::unique_ptr<gl_context>(std::move(c));
}

}  // namespace pace::gl
