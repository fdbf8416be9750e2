// The Vulkan backend's pipelines: objects by handle, each with its variants per kind of target,
// the programs they name and their shader modules (vk_pipelines.cpp builds them).
#pragma once

#include <vulkan/vulkan.h>

#include <compare>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "pace/base/handle.hpp"
#include "pace/base/resource_handles.hpp"
#include "pace/device/pipeline.hpp"
#include "pace/shaders/program_compiler.hpp"

namespace pace::vk {

// The attachment formats and sample count of a target: what a pipeline and a secondary command
// buffer drawing into it are made for (UNDEFINED colour or depth where it has none).
struct vk_attachments {
    VkFormat color = VK_FORMAT_UNDEFINED;
    VkFormat depth = VK_FORMAT_UNDEFINED;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    auto operator<=>(const vk_attachments&) const = default;
};

struct vk_pipeline_object {
    pipeline_desc desc;  // a compute pipeline's: its name and program only
    std::uint64_t key = 0;
    // Built on first use for each kind of target it draws into.
    std::map<vk_attachments, VkPipeline> variants;
    VkPipeline compute = VK_NULL_HANDLE;  // a compute pipeline, built at creation
};

struct vk_pipeline_cache {
    VkPipelineCache cache = VK_NULL_HANDLE;
    handle_pool<std::size_t, pipeline_tag> handles;  // index into objects
    std::vector<vk_pipeline_object> objects;
    std::map<std::uint64_t, std::size_t> by_key;      // pipeline_key -> objects index
    program_set programs;                             // built in and the application's (program_compiler.hpp)
    std::map<std::string, VkShaderModule> modules;    // by "program.vert" / "program.frag"
    std::mutex variants_mutex;                        // range workers may build a pipeline variant at once
};

}  // namespace pace::vk
