// The binary stream loader, then execution of what it loads through the validating layer on the
// null backend: a hostile stream is an error, never a crash, and the backend under the layer
// never meets a mistake (the null backend counts any it meets).
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "pace/stream/command_io.hpp"
#include "pace/base/log.hpp"
#include "pace/device/null_backend.hpp"
#include "pace/device/validating_backend.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const bool quiet = (pace::set_logger([](pace::log_level, pace::log_code, std::string_view) {}), true);
    (void)quiet;
    auto s = pace::load_stream_bytes(std::as_bytes(std::span(data, size)), "fuzz.pcmd");
    if (!s) return 0;
    auto null = pace::make_null_backend();
    pace::backend* inner = null.get();
    auto b = pace::make_validating_backend(std::move(null), {.default_width = 64, .default_height = 64});
    // A few live objects for the stream's handles to name.
    const std::byte bytes[64] = {};
    (void)b->create_buffer({.name = "fuzz.vertices", .initial_data = bytes});
    (void)b->create_pipeline({.name = "fuzz.pipeline", .program = "flat_color"});
    (void)b->execute(*s);
    if (inner->counters().errors != 0) __builtin_trap();
    return 0;
}
