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
    std::uint32_t index = 0;  ///< the slot, as the capturing backend's handle had it
    std::uint32_t generation = 0;  ///< its generation there
    /// Same slot and generation.
    friend bool operator==(const captured_handle&, const captured_handle&) = default;
};

/// A captured buffer: its description and its bytes as the frame began.
struct buffer_record {
    std::string name{};  ///< the buffer's name, as created
    buffer_kind kind = buffer_kind::vertex;  ///< what it holds
    buffer_usage usage = buffer_usage::static_write_only;  ///< how the frames write it
    std::vector<std::byte> bytes{};  ///< the whole buffer as the frame began
};

/// A captured texture: its description and its texels.
struct texture_record {
    std::string name{};  ///< the texture's name, as created
    /// texels @{
    std::uint32_t width = 0, height = 0;
    /// @}
    texture_format format = texture_format::rgba8;  ///< its texel format
    bool generate_mipmaps = false;  ///< whether its mipmaps are generated
    std::vector<std::byte> pixels{};  ///< may be empty
};

/// A texture a captured parameter block binds, by slot.
struct parameter_texture {
    captured_handle texture{};  ///< the texture bound, by its captured handle
    sampler_desc sampler{};  ///< how it is sampled
};

/// A captured parameter block: its constants and its textures.
struct parameter_block_record {
    std::string name{};  ///< the block's name, as created
    std::vector<std::byte> constants{};  ///< its constants' bytes
    std::vector<parameter_texture> textures{};  ///< its textures, by slot
};

/// A render target's colour (or depth) texture, as backend::target_texture gave it.
struct target_texture_record {
    captured_handle target{};  ///< the render target, by its captured handle
    bool depth = false;  ///< its depth texture (else its colour)
};

/// What a captured resource was made from: one of the descriptions the backend API takes.
using resource_desc = std::variant<buffer_record, texture_record, pipeline_desc, parameter_block_record,
                                   render_target_desc, target_texture_record, compute_pipeline_desc>;

/// One captured resource with the handle the frame's stream names it by.
struct resource {
    captured_handle handle{};  ///< the handle the stream names it by
    resource_desc desc{};  ///< what it was made from
};

/// "buffer", "texture", "pipeline", "parameter_block", "render_target", "target_texture",
/// "compute_pipeline".
std::string_view kind_name(const resource_desc& d);

/// The backend's handle pools: a handle is unique within its pool. A texture taken from a target
/// is a texture, a compute pipeline a pipeline; every other kind is its own pool, in
/// resource_desc's order.
enum handle_pool : int { buffer_pool, texture_pool, pipeline_pool, parameter_block_pool, render_target_pool };

/// The pool a resource's handle belongs to.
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
    /// the default target @{
    std::uint32_t width = 0, height = 0;
    /// @}
    std::string backend{};                  ///< where it was captured: "gl", "vk", "null"
    std::string device{};  ///< the device it was captured on, as the backend named it
    std::vector<resource> resources{};      ///< in creation order
    command_stream stream{};                ///< the frame, whole
};

/// Limits on what a capture may hold.
inline constexpr std::uint64_t max_manifest_bytes = 64ull << 20;
inline constexpr std::uint64_t max_data_bytes = 2ull << 30;  ///< The largest data.bin read.
inline constexpr std::size_t max_resources = 1u << 20;  ///< The most resources a capture holds.
inline constexpr std::uint32_t max_passes = 4096;  ///< The most passes a captured frame holds.
inline constexpr int max_manifest_depth = 16;  ///< The deepest nesting of capture.json read.

/// Writes DIR/capture.json, DIR/data.bin and DIR/frame.pace (DIR is made if missing).
status save(const frame_capture& c, const std::filesystem::path& dir);

/// Reads a capture folder, every file bounded.
result<frame_capture> load(const std::filesystem::path& dir);

/// The same from the three files' contents; `name` stands for the folder in errors.
result<frame_capture> parse(std::string_view manifest, std::span<const std::byte> data,
                            std::span<const std::byte> stream, std::string_view name = "<capture>");

}  // namespace pace::capture
