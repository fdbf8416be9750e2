// The OBJ importer from a file, with the MTL files it names: the input up to its first NUL byte
// is model.obj, the rest is m.mtl beside it, in a folder of the fuzzer's own.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "pace/base/log.hpp"
#include "pace/assets/obj_import.hpp"
#include "split_input.hpp"

namespace {

std::filesystem::path folder() {
    static const std::filesystem::path dir = [] {
        auto d = std::filesystem::temp_directory_path() / ("pace_fuzz_obj_" + std::to_string(getpid())) / "model";
        std::filesystem::create_directories(d);
        return d;
    }();
    return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const bool quiet = (pace::set_logger([](pace::log_level, pace::log_code, std::string_view) {}), true);
    (void)quiet;
    const auto [obj, mtl] = split_at_nul(data, size);
    std::ofstream(folder() / "model.obj", std::ios::binary | std::ios::trunc) << obj;
    std::ofstream(folder() / "m.mtl", std::ios::binary | std::ios::trunc) << mtl;
    auto mesh = pace::import_obj(folder() / "model.obj");
    if (mesh) {
        for (std::uint32_t i : mesh->indices)
            if (i >= mesh->positions.size()) __builtin_trap();
        // A texture path it returns lies inside the model's folder.
        for (const pace::material_data& m : mesh->materials) {
            if (m.diffuse_texture.empty()) continue;
            const auto rel = std::filesystem::path(m.diffuse_texture).lexically_relative(folder());
            if (rel.empty() || *rel.begin() == "..") __builtin_trap();
        }
    }
    return 0;
}
