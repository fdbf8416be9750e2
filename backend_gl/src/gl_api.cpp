#include "pace/gl/gl_api.hpp"

namespace pace::gl {

status gl_api::load(const std::function<void*(const char*)>& get_proc) {
    std::string missing;
#define PACE_GL_LOAD(type, name)                                       \
    p##name = reinterpret_cast<type>(get_proc("gl" #name));            \
    if (!p##name) missing += (missing.empty() ? "gl" : ", gl") + std::string(#name);
    PACE_GL_FUNCTIONS(PACE_GL_LOAD)
#undef PACE_GL_LOAD
    if (!missing.empty())
        return make_error(log_code::device_creation_failed, "the GL context lacks " + missing);
    return {};
}

}  // namespace pace::gl
