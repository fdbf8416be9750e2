#include "backend_cases.hpp"

#ifdef PACE_HAVE_GL
#include "pace/gl/gl_backend.hpp"
#endif
#ifdef PACE_HAVE_VK
#include "pace/vk/vk_backend.hpp"
#endif

namespace pace::test {

void register_backends() {
#ifdef PACE_HAVE_GL
    gl::register_gl_backend();
#endif
#ifdef PACE_HAVE_VK
    vk::register_vk_backend();
#endif
}

std::vector<backend_case> headless_cases() {
    std::vector<backend_case> cases;
#ifdef PACE_HAVE_GL
    cases.push_back({"gl", "osmesa"});
    cases.push_back({"gl", "egl"});
    cases.push_back({"gl", "zink"});  // Mesa's GL over the Vulkan driver: a third implementation
#endif
#ifdef PACE_HAVE_VK
    cases.push_back({"vk", ""});
#endif
    return cases;
}

}  // namespace pace::test
