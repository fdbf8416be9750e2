/// \file
/// Results of operations that can fail. Resource creation and I/O return a result that says what
/// failed and why; nothing in the frame loop throws across the public API.
#pragma once

#include <cassert>
#include <string>
#include <utility>
#include <variant>

#include "pace/base/log.hpp"

namespace pace {

/// What went wrong: a log code and a message that names the input and the problem.
struct error {
    log_code code = log_code::invalid_argument;  ///< what kind of failure
    std::string message{};  ///< what failed and why, naming the input
};

/// A value or the error that prevented it.
template <class T>
class [[nodiscard]] result {
public:
    /// A value.
    result(T value) : state_(std::move(value)) {}
    /// A failure.
    result(error e) : state_(std::move(e)) {}

    /// Whether it holds a value.
    bool ok() const { return state_.index() == 0; }
    /// Whether it holds a value.
    explicit operator bool() const { return ok(); }

    /// The value; only when ok().
    T& value() & { assert(ok()); return std::get<0>(state_); }
    /// The value; only when ok().
    const T& value() const& { assert(ok()); return std::get<0>(state_); }
    /// The value, moved out; only when ok().
    T&& value() && { assert(ok()); return std::get<0>(std::move(state_)); }
    /// The value; only when ok().
    T& operator*() & { return value(); }
    /// The value; only when ok().
    const T& operator*() const& { return value(); }
    /// The value's members; only when ok().
    T* operator->() { return &value(); }
    /// The value's members; only when ok().
    const T* operator->() const { return &value(); }

    /// The failure; only when !ok().
    const error& err() const { assert(!ok()); return std::get<1>(state_); }

private:
    std::variant<T, error> state_;
};

/// A result with no value: success, or an error.
class [[nodiscard]] status {
public:
    status() = default;
    /// A failure.
    status(error e) : failed_(true), error_(std::move(e)) {}

    /// Whether it succeeded.
    bool ok() const { return !failed_; }
    /// Whether it succeeded.
    explicit operator bool() const { return ok(); }
    /// The failure; only when !ok().
    const error& err() const { assert(failed_); return error_; }

private:
    bool failed_ = false;
    error error_;
};

/// An error of `code` with `message`.
inline error make_error(log_code code, std::string message) { return error{code, std::move(message)}; }

}  // namespace pace
