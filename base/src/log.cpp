#include "pace/base/log.hpp"

#include <cstdio>
#include <mutex>

namespace pace {

namespace {

std::mutex logger_mutex;
logger_fn current_logger;

void default_logger(log_level level, log_code code, std::string_view message) {
    if (level < log_level::warning) return;
    std::fprintf(stderr, "pace: %.*s [%.*s]: %.*s\n", int(to_string(level).size()), to_string(level).data(),
                 int(to_string(code).size()), to_string(code).data(), int(message.size()), message.data());
}

}  // namespace

std::string_view to_string(log_code code) {
    switch (code) {
#define PACE_LOG_CODE_NAME(name) \
    case log_code::name: return #name;
        PACE_LOG_CODES(PACE_LOG_CODE_NAME)
#undef PACE_LOG_CODE_NAME
    }
    return "unknown";
}

std::string_view to_string(log_level level) {
    switch (level) {
        case log_level::debug: return "debug";
        case log_level::info: return "info";
        case log_level::warning: return "warning";
        case log_level::error: return "error";
    }
    return "unknown";
}

void set_logger(logger_fn fn) {
    std::lock_guard lock(logger_mutex);
    current_logger = std::move(fn);
}

void log(log_level level, log_code code, std::string_view message) {
    std::lock_guard lock(logger_mutex);
    if (current_logger)
        current_logger(level, code, message);
    else
        default_logger(level, code, message);
}

}  // namespace pace
