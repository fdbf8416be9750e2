/// \file
/// The GL function table, generated from gl_functions.inc. One instance per context; calls read
/// `gl.CreateBuffers(...)`. Every call made through it is counted for the report.
#pragma once

#include <GL/glcorearb.h>

#include <cstdint>
#include <functional>
#include <string>

#include "pace/gl/gl_functions.inc"
#include "pace/base/result.hpp"

namespace pace::gl {

/// The GL entry points Pace calls, loaded once per context.
struct gl_api {
    /// pName is the raw entry point; Name(...) calls it and counts the call, in all and per
    /// entry point (nName), so the report can give state changes by kind.
#define PACE_GL_MEMBER(type, name)              \
    type p##name = nullptr;                     \
    mutable std::uint64_t n##name = 0;          \
    template <class... A>                       \
    auto name(A... args) const {                \
        ++calls;                                \
        ++n##name;                              \
        return p##name(args...);                \
    }
    PACE_GL_FUNCTIONS(PACE_GL_MEMBER)
#undef PACE_GL_MEMBER

    mutable std::uint64_t calls = 0;  ///< GL calls made through the table (counted for the profiler's detail)

    /// Loads every entry point; fails naming the ones the context does not provide.
    status load(const std::function<void*(const char*)>& get_proc);
};

}  // namespace pace::gl
