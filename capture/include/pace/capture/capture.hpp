/// \file
/// A captured frame: every backend resource the frame uses (buffers with their
/// contents, textures with their texels, pipelines, parameter blocks, render targets and the
/// textures taken from them), in the order they were created, and the frame's command stream.
/// Replayed (replay.hpp) on any backend, it draws the frame again, so a frame captured on one
/// API is compared and timed on another.
/// 
/// On disk a capture is a folder of three files:
///   capture.json   the manifest: the frame's size, where it was captured, every resource
///   data.bin       the bytes the manifest's resources point into (offset, size)
///   frame.pace     the stream (command_io.hpp's binary stream file)
/// Every reader bounds what it reads; a manifest that is not one, a range outside data.bin or a
/// resource that names one that is not an earlier resource of the right kind is an error naming
/// the resource, never a crash.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "pace/device/buffer.hpp"
#include "pace/stream/command_stream.hpp"
#include "pace/device/parameter_block.hpp"
#include "pace/device/pipeline.hpp"
#include "pace/device/render_target.hpp"
#include "pace/base/resource_handles.hpp"
#include "pace/base/result.hpp"
#include "pace/device/texture.hpp"

namespace pace::capture {

/// The handle a resource had where it was captured: the stream refers to it by this value.
struct captured_handle {
    std::uint32_t index = 0;
    std::uint32_t generation = 0;
    friend bool operator==(const captured_handle&, const captured_handle&) = default;
};

/// A captured buffer: its description and its bytes as the frame began.
struct buffer_record {
    std::string name{};
    buffer_kind kind = buffer_kind::vertex;
    buffer_usage usage = buffer_usage::static_write_only;
    std::vector<std::byte> bytes{};  ///< the whole buffer as the frame began
};

/// A captured texture: its description and its texels.
struct texture_record {
    std::string name{};
    std::uint32_t width = 0, height = 0;
    texture_format format = texture_format::rgba8;
    bool generate_mipmaps = false;
    std::vector<std::byte> pixels{};  ///< may be empty
};

/// A texture a captured parameter block binds, by slot.
struct parameter_texture {
    captured_handle texture{};
    sampler_desc sampler{};
};

/// A captured parameter block: its constants and its textures.
struct parameter_block_record {
    std::string name{};
    std::vector<std::byte> constants{};
    std::vector<parameter_texture> textures{};
};

/// A render target's colour (or depth) texture, as backend::target_texture gave it.
struct target_texture_record {
    captured_handle target{};
    bool depth = false;
};

using resource_desc = std::variant<buffer_record, texture_record, pipeline_desc, parameter_block_record,
                                   render_target_desc, target_texture_record, compute_pipeline_desc>;

/// One captured resource with the handle the frame's stream names it by.
struct resource {
    captured_handle handle{};
    resource_desc desc{};
};

/// "buffer", "texture", "pipeline", "parameter_block", "render_target", "target_texture",
/// "compute_pipeline".
std::string_view kind_name(const resource_desc& d);

/// The backend's handle pools: a handle is unique within its pool. A texture taken from a target
/// is a texture, a compute pipeline a pipeline; every other kind is its own pool, in
/// resource_desc's order.
enum handle_pool : int { buffer_pool, texture_pool, pipeline_pool, parameter_block_pool, render_target_pool };

inline handle_pool pool_of(const resource_desc& d) {
    if (std::holds_alternative<target_texture_record>(d)) return texture_pool;
    if (std::holds_alternative<compute_pipeline_desc>(d)) return pipeline_pool;
    return handle_pool(d.index());
}

/// The pool of a handle type, or -1 for a type that is not a backend handle.
template <class H>
constexpr int pool_of_handle() {
    if constexpr (std::is_same_v<H, buffer_handle>) return buffer_pool;
    else if constexpr (std::is_same_v<H, texture_handle>) return texture_pool;
    else if constexpr (std::is_same_v<H, pipeline_handle>) return pipeline_pool;
    else if constexpr (std::is_same_v<H, parameter_block_handle>) return parameter_block_pool;
    else if constexpr (std::is_same_v<H, render_target_handle>) return render_target_pool;
    else return -1;
}

/// A frame captured whole: its resources, its stream and the image it drew.
struct frame_capture {
    std::uint32_t width = 0, height = 0;  ///< the default target
    std::string backend{};                  ///< where it was captured: "gl", "vk", "null"
    std::string device{};
    std::vector<resource> resources{};      ///< in creation order
    command_stream stream{};                ///< the frame, whole
};

/// Limits on what a capture may hold.
inline constexpr std::uint64_t max_manifest_bytes = 64ull << 20;
inline constexpr std::uint64_t max_data_bytes = 2ull << 30;
inline constexpr std::size_t max_resources = 1u << 20;
inline constexpr int max_manifest_depth = 16;

/// Writes DIR/capture.json, DIR/data.bin and DIR/frame.pace (DIR is made if missing).
status save(const frame_capture& c, const std::filesystem::path& dir);

/// Reads a capture folder, every file bounded.
result<frame_capture> load(const std::filesystem::path& dir);

/// The same from the three files' contents; `name` stands for the folder in errors.
result<frame_capture> parse(std::string_view manifest, std::span<const std::byte> data,
                            std::span<const std::byte> stream, std::string_view name = "<capture>");

}  // namespace pace::capture
