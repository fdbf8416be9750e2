// Linking pace::gl makes "gl" a backend name with no call: the library's link interface
// marks pace_gl_autoregistered undefined (LINKER:--undefined), so the linker keeps this object
// from the archive, and its initializer registers the backend before main. Registering again
// (register_gl_backend) replaces the entry, so an explicit call still works.
#include "pace/gl/gl_backend.hpp"

extern "C" {
extern const int pace_gl_autoregistered;
const int pace_gl_autoregistered = (pace::gl::register_gl_backend(), 1);
}
