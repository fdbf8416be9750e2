// Linking pace::vk makes "vk" a backend name with no call: the library's link interface
// marks pace_vk_autoregistered undefined (LINKER:--undefined), so the linker keeps this object
// from the archive, and its initializer registers the backend before main. Registering again
// (register_vk_backend) replaces the entry, so an explicit call still works.
#include "pace/vk/vk_backend.hpp"

extern "C" {
extern const int pace_vk_autoregistered;
const int pace_vk_autoregistered = (pace::vk::register_vk_backend(), 1);
}
