// The OBJ importer from memory: the input up to its first NUL byte is the OBJ, the rest its MTL.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "pace/base/log.hpp"
#include "pace/assets/obj_import.hpp"
#include "split_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const bool quiet = (pace::set_logger([](pace::log_level, pace::log_code, std::string_view) {}), true);
    (void)quiet;
    const auto [obj, mtl] = split_at_nul(data, size);
    auto mesh = pace::import_obj_text(obj, mtl, "fuzz.obj");
    if (mesh) {
        // What an import returns is whole: every index names a vertex, every submesh lies in the indices.
        for (std::uint32_t i : mesh->indices)
            if (i >= mesh->positions.size()) __builtin_trap();
        for (const pace::submesh_data& s : mesh->submeshes)
            if (std::uint64_t(s.first_index) + s.index_count > mesh->indices.size() || s.material >= mesh->materials.size())
                __builtin_trap();
    }
    return 0;
}
