#include "pace/device/buffer.hpp"

namespace pace {

result<std::uint64_t> checked_size(const buffer_desc& d) {
    const std::uint64_t size = d.size ? d.size : d.initial_data.size();
    if (size == 0) return make_error(log_code::invalid_argument, "buffer '" + d.name + "': size is 0");
    if (d.initial_data.size() > size)
        return make_error(log_code::invalid_argument, "buffer '" + d.name + "': initial data larger than size");
    // A ring's regions move from frame to frame under the shaders that write them.
    if (d.kind == buffer_kind::storage && d.usage == buffer_usage::dynamic_discardable)
        return make_error(log_code::invalid_argument, "buffer '" + d.name + "': a storage buffer is not dynamic_discardable");
    return size;
}

status check_update(std::string_view name, std::uint64_t size, std::uint64_t offset, std::uint64_t bytes) {
    if (offset <= size && bytes <= size - offset) return {};
    return make_error(log_code::out_of_range, "update_buffer '" + std::string(name) + "': " + std::to_string(bytes) +
                                                  " bytes at " + std::to_string(offset) + " exceed its " +
                                                  std::to_string(size));
}

result<std::uint64_t> read_range(std::string_view name, std::uint64_t size, std::uint64_t offset, std::uint64_t bytes) {
    const std::uint64_t n = bytes ? bytes : (offset <= size ? size - offset : 0);
    if (offset <= size && n <= size - offset) return n;
    return make_error(log_code::out_of_range, "read_buffer '" + std::string(name) + "': " + std::to_string(n) + " bytes at " +
                                                  std::to_string(offset) + " exceed its " + std::to_string(size));
}

error not_mapped(std::string_view name, buffer_usage usage) {
    return {log_code::invalid_argument, "map_buffer '" + std::string(name) + "': a " + std::string(to_string(usage)) +
                                            " buffer; only buffers made with usage mapped can be mapped"};
}

std::string_view to_string(buffer_usage usage) {
    switch (usage) {
        case buffer_usage::static_: return "static";
        case buffer_usage::dynamic: return "dynamic";
        case buffer_usage::static_write_only: return "static_write_only";
        case buffer_usage::dynamic_write_only: return "dynamic_write_only";
        case buffer_usage::dynamic_discardable: return "dynamic_discardable";
        case buffer_usage::mapped: return "mapped";
    }
    return "unknown";
}

std::string_view to_string(buffer_kind kind) {
    switch (kind) {
        case buffer_kind::vertex: return "vertex";
        case buffer_kind::index: return "index";
        case buffer_kind::instance: return "instance";
        case buffer_kind::uniform: return "uniform";
        case buffer_kind::storage: return "storage";
    }
    return "unknown";
}

}  // namespace pace
