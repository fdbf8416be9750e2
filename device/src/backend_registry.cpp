#include "pace/device/backend_registry.hpp"

#include <algorithm>
#include <list>
#include <mutex>

#include "pace/device/null_backend.hpp"
#include "pace/device/validating_backend.hpp"

namespace pace {

namespace {

struct registry {
    std::mutex mutex;
    std::list<backend_entry> entries;  // a list: pointers handed out stay valid when one is inserted

    registry() {
        entries.push_back({"null", "records and counts commands; draws nothing",
                           [](const backend_options& o) -> result<std::unique_ptr<backend>> {
                               // It has neither contexts nor devices: a choice of one is a mistake.
                               if (!o.context.empty())
                                   return make_error(log_code::invalid_argument,
                                                     "null: takes no context (got '" + o.context + "'); it draws nothing");
                               if (!o.device.empty())
                                   return make_error(log_code::invalid_argument,
                                                     "null: takes no device (got '" + o.device + "'); it draws nothing");
                               return make_null_backend(o);
                           },
                           [] { return std::vector<std::string>{"available"}; }});
    }
};

registry& get() {
    static registry r;
    return r;
}

}  // namespace

void register_backend(backend_entry entry) {
    registry& r = get();
    std::lock_guard lock(r.mutex);
    for (backend_entry& e : r.entries)
        if (e.name == entry.name) {
            e = std::move(entry);
            return;
        }
    // null first, then by name: the order backends register in (initializers of libraries
    // linked in any order) never shows in a listing.
    auto at = std::find_if(std::next(r.entries.begin()), r.entries.end(), [&](const backend_entry& e) { return e.name > entry.name; });
    r.entries.insert(at, std::move(entry));
}

std::vector<const backend_entry*> registered_backends() {
    registry& r = get();
    std::lock_guard lock(r.mutex);
    std::vector<const backend_entry*> out;
    for (const backend_entry& e : r.entries) out.push_back(&e);
    return out;
}

std::string backend_names() {
    std::string names;
    for (const backend_entry* e : registered_backends()) names += (names.empty() ? "" : ", ") + e->name;
    return names;
}

bool backend_needs_main_thread(std::string_view name, const backend_options& options) {
    for (const backend_entry* e : registered_backends())
        if (e->name == name) return e->needs_main_thread && e->needs_main_thread(options);
    return false;
}

result<std::unique_ptr<backend>> make_backend(std::string_view name, const backend_options& options) {
    for (const backend_entry* e : registered_backends())
        if (e->name == name) {
            auto made = e->create(options);
            if (!made || !options.validate) return made;
            return make_validating_backend(std::move(*made), {.default_width = options.width, .default_height = options.height});
        }
    return make_error(log_code::unknown_backend,
                      "unknown backend '" + std::string(name) + "'; available: " + backend_names());
}

}  // namespace pace
