#include "pace/device/memory_ledger.hpp"

#include "pace/device/backend.hpp"
#include "pace/device/render_target.hpp"

namespace pace {

std::uint64_t texture_bytes(std::uint32_t width, std::uint32_t height, texture_format format, bool mipmaps, std::uint32_t samples) {
    const std::uint64_t level0 = saturating_mul(saturating_mul(saturating_mul(width, height), bytes_per_texel(format)), samples);
    // A full mipmap chain adds a third of the top level (1/4 + 1/16 + ...), rounded up.
    return mipmaps ? saturating_add(level0, level0 / 3 + 1) : level0;
}

render_target_bytes target_bytes(const render_target_desc& d, extent2d size) {
    render_target_bytes out;
    if (d.has_color)
        out.color = saturating_add(texture_bytes(size.width, size.height, d.color_format, false, d.samples),
                                   d.samples > 1 ? texture_bytes(size.width, size.height, d.color_format) : 0);
    if (d.has_depth) out.depth = texture_bytes(size.width, size.height, d.depth_format, false, d.samples);
    return out;
}

memory_ledger::memory_ledger(std::string_view backend, const backend_options& options)
    : account_("backend " + std::string(backend), options.memory_budget), fail_at_(options.fail_allocation) {}

status memory_ledger::allocate(std::uint64_t bytes, std::string_view what) {
    if (fail_at_ >= 0 && made_.fetch_add(1, std::memory_order_relaxed) == fail_at_)
        return make_error(log_code::device_creation_failed, std::string(what) + ": out of device memory (allocation " +
                                                                std::to_string(fail_at_) + " made to fail)");
    return account_.charge(bytes, what);
}

}  // namespace pace
