// The Vulkan backend's resources and the handle pools that own them (vk_resources.cpp makes
// and frees them).
#pragma once

#include <vulkan/vulkan.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "pace/base/handle.hpp"
#include "pace/base/resource_handles.hpp"
#include "pace/device/buffer.hpp"
#include "pace/device/parameter_block.hpp"
#include "pace/device/render_target.hpp"
#include "pace/device/texture.hpp"
#include "vk_memory.hpp"

namespace pace::vk {

struct vk_buffer {
    std::string name;
    buffer_usage usage;
    VkDeviceSize size = 0;        // as asked; a ring holds frames_in_flight of these
    VkBuffer buffer = VK_NULL_HANDLE;
    vk_allocation memory;
    bool ring = false;            // dynamic_discardable: one region per frame in flight
};

struct vk_image {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkImageView depth_view = VK_NULL_HANDLE;  // depth and stencil: the depth aspect alone, for sampling
    vk_allocation memory;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    std::uint32_t width = 0, height = 0, levels = 1;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;  // as of the latest recorded command
    bool owned_by_target = false;
    VkImageView sampled_view() const { return depth_view ? depth_view : view; }
    // The layout it is drawn into as an attachment.
    VkImageLayout attachment_layout() const {
        return aspect == VK_IMAGE_ASPECT_COLOR_BIT                             ? VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL
               : aspect == (VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT) ? VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL
                                                                                     : VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    }
};

struct vk_target {
    render_target_desc desc;  // as created: a resize rebuilds a scaled target from it
    texture_handle color;  // absent in a depth-only target
    texture_handle depth;  // absent when the target has no depth
    std::uint32_t width = 0, height = 0;
    texture_format format = texture_format::rgba8;
    // Multisampled: what passes draw into; the colour resolves into `color` as each pass ends.
    vk_image ms_color, ms_depth;
};

struct vk_parameters {
    VkBuffer ubo = VK_NULL_HANDLE;
    vk_allocation memory;
    VkDescriptorSet set = VK_NULL_HANDLE;
    std::vector<texture_binding> textures;
};

// What the application's handles name: buffers, textures, render targets, parameter blocks;
// the samplers blocks share; the default target, the blank texture empty sampler slots read,
// and the buffer read-backs copy through.
struct vk_pools {
    handle_pool<vk_buffer, buffer_tag> buffers;
    handle_pool<vk_image, texture_tag> textures;
    handle_pool<vk_target, render_target_tag> targets;
    handle_pool<vk_parameters, parameter_block_tag> parameters;
    std::map<std::pair<int, bool>, VkSampler> samplers;
    vk_target default_target;
    texture_handle blank_texture;  // 1x1 white: fills sampler slots a parameter block leaves empty
    // The host-visible buffer read-backs copy through, kept and grown to the largest asked: a
    // fresh one per read of a 3840x2160 frame is 33 MB of new pages to fault in.
    vk_buffer readback{};
};

}  // namespace pace::vk
