/// \file
/// Reading input files within bounds. Every reader of an input (OBJ, MTL, textures, configuration,
/// stream files, images) goes through here, so none can be pointed at a device, a FIFO or a huge
/// file, and none follows a path out of its input's own folder.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "pace/base/result.hpp"

namespace pace {

/// The most bytes each kind of input may hold.
inline constexpr std::uint64_t max_obj_bytes = 128ull << 20;
inline constexpr std::uint64_t max_mtl_bytes = 16ull << 20;  ///< The largest MTL file read.
inline constexpr std::uint64_t max_config_bytes = 4ull << 20;  ///< The largest configuration file read.
inline constexpr std::uint64_t max_stream_file_bytes = 512ull << 20;  ///< The largest command stream file read.
inline constexpr std::uint64_t max_image_file_bytes = 256ull << 20;  ///< The largest image file read.

/// The whole file, when it is a regular file of at most max_bytes. `what` names the input in
/// errors ("OBJ", "configuration"): "scene.obj: the OBJ is 300 MiB; the limit is 128 MiB".
result<std::string> read_file(const std::filesystem::path& path, std::uint64_t max_bytes, std::string_view what);

/// `relative`, named by `owner` (a file), as a path inside owner's folder: an absolute path or
/// one that leaves the folder (through "..", or a link that points elsewhere) is an error.
result<std::filesystem::path> resolve_beside(const std::filesystem::path& owner, std::string_view relative,
                                             std::string_view what);

}  // namespace pace
