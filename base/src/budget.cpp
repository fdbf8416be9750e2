#include "pace/base/budget.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

#include <unistd.h>

namespace pace {

namespace {

constexpr std::uint64_t floor_budget = 256ull << 20;
std::atomic<std::uint64_t> process_budget{0};

}  // namespace

std::string format_bytes(std::uint64_t bytes) {
    if (bytes == std::numeric_limits<std::uint64_t>::max()) return "more than 16 EiB";
    if (bytes < 1024) return std::to_string(bytes) + " B";
    static const char* units[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    double v = double(bytes);
    int u = -1;
    while (v >= 1024.0 && u < 5) v /= 1024.0, ++u;
    char text[32];
    std::snprintf(text, sizeof text, v < 10.0 ? "%.1f %s" : "%.0f %s", v, units[u]);
    return text;
}

result<std::uint64_t> parse_bytes(std::string_view text) {
    auto bad = [&] {
        std::string message(1, '\'');
        message.append(text);
        message.append("' is not a size (e.g. 512M, 1.5G, 4096)");
        return make_error(log_code::invalid_argument, std::move(message));
    };
    double value = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || !std::isfinite(value) || value <= 0) return bad();
    std::string_view unit(end, std::size_t(text.data() + text.size() - end));
    double scale = 1;
    if (unit.size() == 3 && unit.substr(1) == "iB") unit = unit.substr(0, 1);  // "GiB" as "G"
    else if (unit.size() == 2 && unit[1] == 'B') unit = unit.substr(0, 1);    // "GB" as "G": Pace counts in binary units
    if (unit.empty() || unit == "B") scale = 1;
    else if (unit == "K" || unit == "k") scale = 1024.0;
    else if (unit == "M" || unit == "m") scale = 1024.0 * 1024;
    else if (unit == "G" || unit == "g") scale = 1024.0 * 1024 * 1024;
    else if (unit == "T" || unit == "t") scale = 1024.0 * 1024 * 1024 * 1024;
    else return bad();
    const double bytes = value * scale;
    if (bytes < 1 || bytes >= 1.8e19) return bad();
    return std::uint64_t(bytes);
}

std::uint64_t physical_memory_bytes() {
    const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGESIZE);
    return pages > 0 && size > 0 ? saturating_mul(std::uint64_t(pages), std::uint64_t(size)) : 0;
}

std::uint64_t default_memory_budget() { return std::max(physical_memory_bytes() / 32, floor_budget); }

std::uint64_t memory_budget() {
    const std::uint64_t set = process_budget.load(std::memory_order_relaxed);
    return set ? set : default_memory_budget();
}

void set_memory_budget(std::uint64_t bytes) { process_budget.store(bytes, std::memory_order_relaxed); }

memory_account::memory_account(std::string owner, std::uint64_t budget)
    : owner_(std::move(owner)), budget_(budget ? budget : memory_budget()) {}

status memory_account::charge(std::uint64_t bytes, std::string_view what) {
    std::uint64_t held = held_.load(std::memory_order_relaxed);
    for (;;) {
        const std::uint64_t total = saturating_add(held, bytes);
        if (total > budget_) {
            std::string message = (owner_.empty() ? "" : owner_ + ": ") + std::string(what) + " would take " + format_bytes(bytes);
            if (held > 0) message += ", and with the " + format_bytes(held) + " already held that is";
            message += " past the memory budget of " + format_bytes(budget_) + " (--memory-budget sets it)";
            return make_error(log_code::over_budget, message);
        }
        if (held_.compare_exchange_weak(held, total, std::memory_order_relaxed)) return {};
    }
}

void memory_account::release(std::uint64_t bytes) {
    std::uint64_t held = held_.load(std::memory_order_relaxed);
    while (!held_.compare_exchange_weak(held, held >= bytes ? held - bytes : 0, std::memory_order_relaxed)) {
    }
}

bool memory_account::fits(std::uint64_t bytes) const { return saturating_add(held(), bytes) <= budget_; }

}  // namespace pace
