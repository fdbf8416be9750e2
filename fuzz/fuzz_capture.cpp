// The capture reader, then a replay of what it reads through the validating layer on the null
// backend: a hostile capture is an error, never a crash, and the backend under the layer never
// meets a mistake (the null backend counts any it meets).
//
// Input: the manifest up to the first NUL, then a little-endian u32 length L, L bytes of
// data.bin, and the stream file in the rest.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string_view>

#include "pace/capture/capture.hpp"
#include "pace/capture/replay.hpp"
#include "pace/base/log.hpp"
#include "pace/device/null_backend.hpp"
#include "pace/device/validating_backend.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const bool quiet = (pace::set_logger([](pace::log_level, pace::log_code, std::string_view) {}), true);
    (void)quiet;
    const std::span<const std::byte> all = std::as_bytes(std::span(data, size));
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const std::size_t nul = std::min(text.find('\0'), size);
    const std::string_view manifest = text.substr(0, nul);
    std::span<const std::byte> rest = all.subspan(std::min(size, nul + 1));
    std::uint32_t length = 0;
    if (rest.size() >= 4) {
        std::memcpy(&length, rest.data(), 4);  // the fuzzer's own machine: little-endian
        rest = rest.subspan(4);
    }
    const std::size_t data_size = std::min<std::size_t>(length, rest.size());
    auto c = pace::capture::parse(manifest, rest.first(data_size), rest.subspan(data_size), "fuzz");
    if (!c) return 0;
    auto null = pace::make_null_backend();
    pace::backend* inner = null.get();
    auto b = pace::make_validating_backend(std::move(null), {.default_width = c->width, .default_height = c->height});
    auto r = pace::capture::replayer::create(*b, *c);
    if (r) (void)(*r)->frame();
    if (inner->counters().errors != 0) __builtin_trap();
    return 0;
}
