/// \file
/// What an input may cost before it is paid: checked arithmetic on declared numbers, and one
/// memory budget that every load and every backend charges before it allocates. A file's
/// declared counts are multiplied and added with the saturating operations here (a product past
/// 2^64 is 2^64 - 1, which no budget allows), so a number chosen to wrap is refused instead of
/// wrapping an end check back inside a buffer.
///
/// The budget is a number of bytes: by default 1/32 of physical memory (at least 256 MiB),
/// set for the process with set_memory_budget (the tools' --memory-budget) and per backend with
/// backend_options::memory_budget. A memory_account charges costs against it and refuses, with an
/// error that names the input, what it would cost and the budget, the first that goes past.
#pragma once

#include <atomic>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

#include "pace/base/result.hpp"

namespace pace {

/// `a * b`, or the largest std::uint64_t where the product does not fit.
constexpr std::uint64_t saturating_mul(std::uint64_t a, std::uint64_t b) {
    std::uint64_t out = 0;
    return __builtin_mul_overflow(a, b, &out) ? std::numeric_limits<std::uint64_t>::max() : out;
}
/// `a + b`, or the largest std::uint64_t where the sum does not fit.
constexpr std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) {
    std::uint64_t out = 0;
    return __builtin_add_overflow(a, b, &out) ? std::numeric_limits<std::uint64_t>::max() : out;
}

/// Bytes as people read them: "512 B", "3.2 MiB", "1.5 GiB"; the saturated value is "more than 16 EiB".
std::string format_bytes(std::uint64_t bytes);
/// Parses "512M", "1.5G", "4096" (bytes), "2GiB"; empty on anything else or on zero.
result<std::uint64_t> parse_bytes(std::string_view text);

/// The machine's physical memory in bytes; 0 where the system does not say.
std::uint64_t physical_memory_bytes();
/// 1/32 of physical memory, at least 256 MiB (256 MiB where the system does not say).
std::uint64_t default_memory_budget();
/// The budget loads and backends use unless given their own: default_memory_budget() until set.
std::uint64_t memory_budget();
/// Sets the process's budget (0: back to the default).
void set_memory_budget(std::uint64_t bytes);

/// A running total of what one load or one backend holds, against its budget. Thread-safe.
class memory_account {
public:
    /// `owner` names the input or backend in errors ("crowd.gltf", "backend vk"; empty: the caller
    /// names it); `budget` 0 is memory_budget() at construction.
    explicit memory_account(std::string owner, std::uint64_t budget = 0);

    /// Adds `bytes` for `what` ("image 3 (4096x4096 RGBA8)"); past the budget nothing is added and
    /// the error (log_code::over_budget) reads "OWNER: WHAT would take X, and with the Y already
    /// held that is past the memory budget of Z".
    status charge(std::uint64_t bytes, std::string_view what);
    /// Gives back bytes an earlier charge took.
    void release(std::uint64_t bytes);
    /// Whether `bytes` more would fit, without charging them.
    bool fits(std::uint64_t bytes) const;

    std::uint64_t held() const { return held_.load(std::memory_order_relaxed); }  ///< bytes charged and not released
    std::uint64_t budget() const { return budget_; }  ///< the limit
    const std::string& owner() const { return owner_; }  ///< what errors name

private:
    std::string owner_;
    std::uint64_t budget_;
    std::atomic<std::uint64_t> held_{0};
};

}  // namespace pace
