// The frame library alone: a render job's sort key, and the null backend by name.
#include <cstdio>

#include <pace/device/backend_registry.hpp>
#include <pace/frame/sort_key.hpp>

int main() {
    auto backend = pace::make_backend("null", {.width = 16, .height = 16});
    if (!backend) return std::fprintf(stderr, "frame_only: %s\n", backend.err().message.c_str()), 1;
    std::printf("frame_only: %s\n", std::string((*backend)->name()).c_str());
    return 0;
}
