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
    log_code code = log_code::invalid_argument;
    std::string message{};
};

/// A value or the error that prevented it.
template <class T>
class [[nodiscard]] result {
public:
    result(T value) : state_(std::move(value)) {}
    result(error e) : state_(std::move(e)) {}

    bool ok() const { return state_.index() == 0; }
    explicit operator bool() const { return ok(); }

    T& value() & { assert(ok()); return std::get<0>(state_); }
    const T& value() const& { assert(ok()); return std::get<0>(state_); }
    T&& value() && { assert(ok()); return std::get<0>(std::move(state_)); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }

    const error& err() const { assert(!ok()); return std::get<1>(state_); }

private:
    std::variant<T, error> state_;
};

/// A result with no value: success, or an error.
class [[nodiscard]] status {
public:
    status() = default;
    status(error e) : failed_(true), error_(std::move(e)) {}

    bool ok() const { return !failed_; }
    explicit operator bool() const { return ok(); }
    const error& err() const { assert(failed_); return error_; }

private:
    bool failed_ = false;
    error error_;
};

inline error make_error(log_code code, std::string message) { return error{code, std::move(message)}; }

}  // namespace pace
