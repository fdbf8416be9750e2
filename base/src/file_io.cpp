#include "pace/base/file_io.hpp"

#include <fstream>
#include <system_error>

namespace pace {

namespace {

std::string mebibytes(std::uint64_t bytes) {
    return bytes >= (1ull << 20) ? std::to_string(bytes >> 20) + " MiB" : std::to_string(bytes) + " bytes";
}

}  // namespace

result<std::string> read_file(const std::filesystem::path& path, std::uint64_t max_bytes, std::string_view what) {
    std::error_code ec;
    const std::filesystem::file_status st = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(st))
        return make_error(log_code::file_not_found, path.string() + ": cannot open the " + std::string(what) + ": no such file");
    if (!std::filesystem::is_regular_file(st))
        return make_error(log_code::io_error, path.string() + ": not a regular file; the " + std::string(what) +
                                                  " must be a file, not a device, a pipe or a folder");
    const std::uint64_t size = std::filesystem::file_size(path, ec);
    if (ec) return make_error(log_code::io_error, path.string() + ": cannot read its size: " + ec.message());
    if (size > max_bytes)
        return make_error(log_code::input_too_large, path.string() + ": the " + std::string(what) + " is " + mebibytes(size) +
                                                         "; the limit is " + mebibytes(max_bytes));
    std::ifstream f(path, std::ios::binary);
    if (!f) return make_error(log_code::file_not_found, path.string() + ": cannot open file");
    std::string text(size, '\0');
    f.read(text.data(), std::streamsize(size));
    // A file that shrank while read is read as far as it goes; one that grew is cut at its size.
    text.resize(std::size_t(f.gcount()));
    if (f.bad()) return make_error(log_code::io_error, path.string() + ": read failed");
    return text;
}

result<std::filesystem::path> resolve_beside(const std::filesystem::path& owner, std::string_view relative,
                                             std::string_view what) {
    const std::filesystem::path rel(relative);
    const std::string where = owner.string() + ": " + std::string(what) + " '" + std::string(relative) + "'";
    if (relative.empty()) return make_error(log_code::invalid_path, where + ": empty path");
    if (rel.is_absolute() || rel.has_root_name())
        return make_error(log_code::invalid_path, where + " is an absolute path; it must lie beside the file that names it");
    const std::filesystem::path folder = owner.parent_path().empty() ? std::filesystem::path(".") : owner.parent_path();
    const std::filesystem::path joined = (folder / rel).lexically_normal();
    const std::filesystem::path inside = joined.lexically_relative(folder.lexically_normal());
    if (inside.empty() || *inside.begin() == "..")
        return make_error(log_code::invalid_path, where + " leaves the folder of the file that names it");
    // Links may still point elsewhere: compare the real paths too.
    std::error_code ec;
    const std::filesystem::path real_folder = std::filesystem::weakly_canonical(folder, ec);
    const std::filesystem::path real = std::filesystem::weakly_canonical(joined, ec);
    if (!ec) {
        const std::filesystem::path real_inside = real.lexically_relative(real_folder);
        if (real_inside.empty() || *real_inside.begin() == "..")
            return make_error(log_code::invalid_path, where + " leads out of the folder of the file that names it");
    }
    return joined;
}

}  // namespace pace
