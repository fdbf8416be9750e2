/// \file
/// What a backend holds in device memory, against its budget: every backend charges each
/// allocation (buffers, textures, render targets and their multisample and staging copies) here
/// before it makes it and gives it back when it frees it, so a description that would take more
/// than the budget (backend_options::memory_budget; the process's, budget.hpp, by default) is
/// refused with an error that names it, before the device or the driver is asked. Tests make the
/// Nth allocation fail as if the device were out of memory (backend_options::fail_allocation),
/// and every backend must turn that into an error, never a crash.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <string_view>

#include "pace/base/budget.hpp"
#include "pace/device/texture.hpp"

namespace pace {

struct backend_options;
struct render_target_desc;
struct extent2d;

/// Bytes of a width x height texture of `format`, with its mipmap chain when `mipmaps` (saturating).
std::uint64_t texture_bytes(std::uint32_t width, std::uint32_t height, texture_format format, bool mipmaps = false,
                            std::uint32_t samples = 1);

/// What a render target of `size` pixels holds (saturating).
struct render_target_bytes {
    std::uint64_t color = 0;  ///< its colour samples and, multisampled, the texture they resolve into
    std::uint64_t depth = 0;  ///< its depth samples (a multisampled target's depth is never resolved)
    /// Both.
    std::uint64_t total() const { return saturating_add(color, depth); }
};
/// The bytes a target of this description holds at `size` (target_extent's).
render_target_bytes target_bytes(const render_target_desc& d, extent2d size);

/// One backend's account of its device memory.
class memory_ledger {
public:
    /// `backend` names it in errors ("vk"); the budget and the injected failure from `options`.
    memory_ledger(std::string_view backend, const backend_options& options);

    /// Before an allocation of `bytes` for `what` ("texture 'albedo' (4096x4096 rgba8)"): the
    /// failure a test injected (log_code::device_creation_failed, "out of device memory"), the
    /// budget's refusal (log_code::over_budget), or success, with the bytes charged.
    status allocate(std::uint64_t bytes, std::string_view what);
    /// Gives back what allocate charged.
    void free(std::uint64_t bytes) { account_.release(bytes); }
    /// Bytes held now.
    std::uint64_t held() const { return account_.held(); }

private:
    memory_account account_;
    std::int64_t fail_at_;
    std::atomic<std::int64_t> made_{0};
};

}  // namespace pace
