/// \file
/// The error for a handle that does not name a live object: stale (its object was destroyed) or
/// invalid (never valid, or from another pool). One wording for every backend and pool.
#pragma once

#include <string>
#include <string_view>

#include "pace/base/handle.hpp"
#include "pace/base/result.hpp"

namespace pace {

/// The error for a handle that is not live: stale (its object was destroyed) or invalid.
template <class Tag>
error not_live(handle_state s, std::string_view what, handle<Tag> h) {
    const bool stale = s == handle_state::stale;
    return make_error(stale ? log_code::stale_handle : log_code::invalid_handle,
                      std::string(stale ? "stale " : "invalid ") + std::string(what) + " handle " +
                          std::to_string(h.index) + ":" + std::to_string(h.generation));
}

/// The same, prefixed by where it was met: "bind_pipeline: stale pipeline handle 3:1".
template <class Tag>
error not_live(handle_state s, std::string_view where, std::string_view what, handle<Tag> h) {
    error e = not_live(s, what, h);
    e.message = std::string(where) + ": " + e.message;
    return e;
}

}  // namespace pace
