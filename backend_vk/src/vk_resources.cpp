// Buffers, images, samplers, render targets and parameter blocks. Static data is uploaded
// through a staging buffer into device-local memory; rings and uniforms stay host-visible.
#include <cstring>

#include "pace/device/handle_error.hpp"

#include "vk_barriers.hpp"
#include "vk_device.hpp"

namespace pace::vk {

namespace {


VkFormat vk_format(texture_format f) {
    switch (f) {
        case texture_format::rgba8: return VK_FORMAT_R8G8B8A8_UNORM;
        case texture_format::srgb8_alpha8: return VK_FORMAT_R8G8B8A8_SRGB;
        case texture_format::depth32f: return VK_FORMAT_D32_SFLOAT;
        case texture_format::rgba16f: return VK_FORMAT_R16G16B16A16_SFLOAT;
        case texture_format::rgba32f: return VK_FORMAT_R32G32B32A32_SFLOAT;
        case texture_format::r32f: return VK_FORMAT_R32_SFLOAT;
        case texture_format::r32ui: return VK_FORMAT_R32_UINT;
        case texture_format::depth24_stencil8: return VK_FORMAT_D24_UNORM_S8_UINT;
    }
    return VK_FORMAT_R8G8B8A8_UNORM;
}

constexpr VkBufferUsageFlags all_buffer_uses = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_INDEX_BUFFER_BIT |
                                               VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                               VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                               VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT;
constexpr VkMemoryPropertyFlags host_memory = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;

}  // namespace

result<vk_buffer> vk_device::make_buffer(const std::string& name, VkDeviceSize size, VkBufferUsageFlags usage,
                                         VkMemoryPropertyFlags memory) {
    vk_buffer b;
    b.name = name;
    b.size = size;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    if (VkResult r = vkCreateBuffer(ctx.device, &info, nullptr, &b.buffer); r != VK_SUCCESS)
        return make_error(log_code::device_creation_failed, "buffer '" + name + "': " + result_name(r));
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(ctx.device, b.buffer, &req);
    auto mem = ctx.memory->allocate(req, memory, "buffer '" + name + "'");
    if (!mem) {
        vkDestroyBuffer(ctx.device, b.buffer, nullptr);
        return mem.err();
    }
    b.memory = *mem;
    if (status s = vk_check(vkBindBufferMemory(ctx.device, b.buffer, b.memory.memory, b.memory.offset), "vkBindBufferMemory"); !s) {
        free_buffer(b);
        return make_error(s.err().code, "buffer '" + name + "': " + s.err().message);
    }
    ctx.name_object(VK_OBJECT_TYPE_BUFFER, std::uint64_t(b.buffer), name);
    return b;
}

void vk_device::free_buffer(vk_buffer& b) {
    if (!b.buffer) return;
    vkDestroyBuffer(ctx.device, b.buffer, nullptr);
    ctx.memory->free(b.memory);
    b.buffer = VK_NULL_HANDLE;
}

result<buffer_handle> vk_device::create_buffer(const buffer_desc& d) {
    auto checked = checked_size(d);
    if (!checked) return checked.err();
    const VkDeviceSize size = *checked;
    const bool ring = d.usage == buffer_usage::dynamic_discardable;
    const bool host = ring || d.usage == buffer_usage::dynamic || d.usage == buffer_usage::dynamic_write_only ||
                      d.usage == buffer_usage::mapped;
    auto b = make_buffer(d.name, ring ? size * frames_in_flight : size, all_buffer_uses,
                         host ? host_memory : VkMemoryPropertyFlags(VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT));
    if (!b) return b.err();
    b->usage = d.usage;
    b->size = size;
    b->ring = ring;
    if (!d.initial_data.empty()) {
        if (host) {
            for (std::uint32_t i = 0; i < (ring ? frames_in_flight : 1u); ++i)
                std::memcpy(b->memory.mapped + i * size, d.initial_data.data(), d.initial_data.size());
        } else {
            auto staging = make_buffer(d.name + ".staging", d.initial_data.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, host_memory);
            if (!staging) {
                free_buffer(*b);
                return staging.err();
            }
            std::memcpy(staging->memory.mapped, d.initial_data.data(), d.initial_data.size());
            const status s = submit_now([&](VkCommandBuffer cmd) {
                const VkBufferCopy region{0, 0, d.initial_data.size()};
                vkCmdCopyBuffer(cmd, staging->buffer, b->buffer, 1, &region);
            });
            free_buffer(*staging);
            if (!s) {
                free_buffer(*b);
                return s.err();
            }
        }
    }
    return pools.buffers.insert(std::move(*b));
}

status vk_device::update_buffer(buffer_handle h, std::uint64_t offset, std::span<const std::byte> bytes) {
    vk_buffer* b = pools.buffers.get(h);
    if (!b) return not_live(pools.buffers.state(h), "buffer", h);
    if (status s = check_update(b->name, b->size, offset, bytes.size()); !s) return s;
    if (bytes.empty()) return {};
    if (b->ring || b->usage == buffer_usage::mapped) {  // the writer keeps frames in flight apart
        std::memcpy(b->memory.mapped + ring_base(*b) + offset, bytes.data(), bytes.size());
        return {};
    }
    // Outside a frame: wait until no submitted frame reads the buffer, then write it.
    if (status s = finish(); !s) return s;
    if (b->memory.mapped) {
        std::memcpy(b->memory.mapped + offset, bytes.data(), bytes.size());
        return {};
    }
    auto staging = make_buffer(b->name + ".staging", bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, host_memory);
    if (!staging) return staging.err();
    std::memcpy(staging->memory.mapped, bytes.data(), bytes.size());
    const status s = submit_now([&](VkCommandBuffer cmd) {
        const VkBufferCopy region{0, offset, bytes.size()};
        vkCmdCopyBuffer(cmd, staging->buffer, b->buffer, 1, &region);
    });
    free_buffer(*staging);
    return s;
}

result<std::span<std::byte>> vk_device::map_buffer(buffer_handle h) {
    vk_buffer* b = pools.buffers.get(h);
    if (!b) return not_live(pools.buffers.state(h), "buffer", h);
    if (b->usage != buffer_usage::mapped) return not_mapped(b->name, b->usage);
    return std::span<std::byte>(b->memory.mapped, std::size_t(b->size));
}

status vk_device::destroy(buffer_handle h) {
    vk_buffer* b = pools.buffers.get(h);
    if (!b) return not_live(pools.buffers.state(h), "buffer", h);
    (void)finish();  // submitted frames may still read it
    free_buffer(*b);
    pools.buffers.erase(h);
    return {};
}

result<vk_image> vk_device::make_image(const std::string& name, std::uint32_t w, std::uint32_t h, std::uint32_t levels,
                                       VkFormat format, VkImageUsageFlags usage, VkSampleCountFlagBits samples) {
    vk_image img;
    img.format = format;
    img.width = w, img.height = h, img.levels = levels;
    img.aspect = format == VK_FORMAT_D32_SFLOAT           ? VK_IMAGE_ASPECT_DEPTH_BIT
                 : format == VK_FORMAT_D24_UNORM_S8_UINT ? VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT
                                                         : VK_IMAGE_ASPECT_COLOR_BIT;
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {w, h, 1};
    info.mipLevels = levels;
    info.arrayLayers = 1;
    info.samples = samples;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    if (VkResult r = vkCreateImage(ctx.device, &info, nullptr, &img.image); r != VK_SUCCESS)
        return make_error(log_code::device_creation_failed, "image '" + name + "': " + result_name(r));
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(ctx.device, img.image, &req);
    auto mem = ctx.memory->allocate(req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT,
                                    "image '" + name + "' (" + std::to_string(w) + "x" + std::to_string(h) + ")");
    if (!mem) {
        vkDestroyImage(ctx.device, img.image, nullptr);
        return mem.err();
    }
    img.memory = *mem;
    // Past here a failure frees what was made: free_image destroys only the views that exist.
    auto failed = [&](const status& s) {
        free_image(img);
        return make_error(s.err().code, "image '" + name + "': " + s.err().message);
    };
    if (status s = vk_check(vkBindImageMemory(ctx.device, img.image, img.memory.memory, img.memory.offset), "vkBindImageMemory"); !s)
        return failed(s);
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = img.image;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = format;
    view.subresourceRange = {img.aspect, 0, levels, 0, 1};
    if (status s = vk_check(vkCreateImageView(ctx.device, &view, nullptr, &img.view), "vkCreateImageView"); !s) return failed(s);
    if (img.aspect == (VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT) && (usage & VK_IMAGE_USAGE_SAMPLED_BIT)) {
        view.subresourceRange.aspectMask = VK_IMAGE_ASPECT_DEPTH_BIT;  // a sampled view reads one aspect
        if (status s = vk_check(vkCreateImageView(ctx.device, &view, nullptr, &img.depth_view), "vkCreateImageView"); !s)
            return failed(s);
    }
    ctx.name_object(VK_OBJECT_TYPE_IMAGE, std::uint64_t(img.image), name);
    ctx.name_object(VK_OBJECT_TYPE_IMAGE_VIEW, std::uint64_t(img.view), name + ".view");
    return img;
}

void vk_device::free_image(vk_image& img) {
    if (!img.image) return;
    if (img.view) vkDestroyImageView(ctx.device, img.view, nullptr);
    if (img.depth_view) vkDestroyImageView(ctx.device, img.depth_view, nullptr);
    vkDestroyImage(ctx.device, img.image, nullptr);
    ctx.memory->free(img.memory);
    img.image = VK_NULL_HANDLE;
}

void vk_device::transition(VkCommandBuffer cmd, vk_image& img, VkImageLayout to) {
    if (img.layout == to) return;
    const VkImageMemoryBarrier2 b = layout_barrier(img.image, img.aspect, img.levels, img.layout, to);
    const VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO, nullptr, 0, 0, nullptr, 0, nullptr, 1, &b};
    vkCmdPipelineBarrier2(cmd, &dep);
    img.layout = to;
}

result<texture_handle> vk_device::create_texture(const texture_desc& d) {
    if (!d.pixels.empty() && d.pixels.size() != std::size_t(d.width) * d.height * bytes_per_texel(d.format))
        return make_error(log_code::invalid_argument, "texture '" + d.name + "': " + std::to_string(d.pixels.size()) +
                                                          " bytes of pixels for " + std::to_string(d.width) + "x" +
                                                          std::to_string(d.height));
    std::uint32_t levels = 1;
    if (d.generate_mipmaps)
        while ((d.width | d.height) >> levels) ++levels;
    const VkFormat format = vk_format(d.format);
    if (levels > 1) {
        VkFormatProperties fp;
        vkGetPhysicalDeviceFormatProperties(ctx.gpu, format, &fp);
        const VkFormatFeatureFlags need = VK_FORMAT_FEATURE_BLIT_SRC_BIT | VK_FORMAT_FEATURE_BLIT_DST_BIT |
                                          VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
        if ((fp.optimalTilingFeatures & need) != need)
            return make_error(log_code::unsupported, "texture '" + d.name + "': the device cannot blit this format for mipmaps");
    }
    const VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                    (d.format == texture_format::depth32f ? VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT : 0);
    auto img = make_image(d.name, d.width, d.height, levels, format, usage);
    if (!img) return img.err();
    result<vk_buffer> staging = make_error(log_code::ok, "");
    if (!d.pixels.empty()) {
        staging = make_buffer(d.name + ".staging", d.pixels.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, host_memory);
        if (!staging) {
            free_image(*img);
            return staging.err();
        }
        std::memcpy(staging->memory.mapped, d.pixels.data(), d.pixels.size());
    }
    const status s = submit_now([&](VkCommandBuffer cmd) {
        transition(cmd, *img, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
        if (!d.pixels.empty()) {
            const VkBufferImageCopy region{0, 0, 0, {img->aspect, 0, 0, 1}, {0, 0, 0}, {d.width, d.height, 1}};
            vkCmdCopyBufferToImage(cmd, staging->buffer, img->image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
        }
        // Mipmaps: each level a linear 2:1 blit of the one above (a box filter, as GL's).
        for (std::uint32_t level = 1; level < levels; ++level) {
            const VkImageMemoryBarrier2 b = layout_barrier(img->image, img->aspect, 1, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                                           VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, level - 1);
            const VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO, nullptr, 0, 0, nullptr, 0, nullptr, 1, &b};
            vkCmdPipelineBarrier2(cmd, &dep);
            const auto sw = std::int32_t(std::max(1u, d.width >> (level - 1))), sh = std::int32_t(std::max(1u, d.height >> (level - 1)));
            const auto dw = std::int32_t(std::max(1u, d.width >> level)), dh = std::int32_t(std::max(1u, d.height >> level));
            const VkImageBlit blit{{img->aspect, level - 1, 0, 1}, {{0, 0, 0}, {sw, sh, 1}},
                                   {img->aspect, level, 0, 1}, {{0, 0, 0}, {dw, dh, 1}}};
            vkCmdBlitImage(cmd, img->image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, img->image,
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_LINEAR);
        }
        // All levels to shader-read: the last is in TRANSFER_DST, the others in TRANSFER_SRC.
        std::vector<VkImageMemoryBarrier2> to_read;
        for (std::uint32_t level = 0; level < levels; ++level) {
            to_read.push_back(layout_barrier(img->image, img->aspect, 1,
                                             level + 1 < levels ? VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL
                                                                : VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, level));
        }
        const VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO, nullptr, 0, 0, nullptr, 0, nullptr,
                                   std::uint32_t(to_read.size()), to_read.data()};
        vkCmdPipelineBarrier2(cmd, &dep);
        img->layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    });
    if (staging) free_buffer(*staging);
    if (!s) {
        free_image(*img);
        return s.err();
    }
    return pools.textures.insert(std::move(*img));
}

status vk_device::destroy(texture_handle h) {
    vk_image* img = pools.textures.get(h);
    if (!img) return not_live(pools.textures.state(h), "texture", h);
    (void)finish();
    free_image(*img);
    pools.textures.erase(h);
    return {};
}

// Every sampler a parameter block may name is made with the device (there are six), so
// binding a texture never creates one and cannot fail.
status vk_device::create_samplers() {
    for (texture_filter filter : {texture_filter::nearest, texture_filter::linear, texture_filter::linear_mipmap})
        for (bool repeat : {false, true}) {
            VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
            info.magFilter = filter == texture_filter::nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
            info.minFilter = info.magFilter;
            // GL_NEAREST / GL_LINEAR sample only level 0: maxLod 0 does the same here.
            info.mipmapMode = filter == texture_filter::linear_mipmap ? VK_SAMPLER_MIPMAP_MODE_LINEAR : VK_SAMPLER_MIPMAP_MODE_NEAREST;
            info.maxLod = filter == texture_filter::linear_mipmap ? VK_LOD_CLAMP_NONE : 0.0f;
            const VkSamplerAddressMode mode = repeat ? VK_SAMPLER_ADDRESS_MODE_REPEAT : VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
            info.addressModeU = info.addressModeV = info.addressModeW = mode;
            VkSampler sampler = VK_NULL_HANDLE;
            PACE_VK_TRY(vkCreateSampler(ctx.device, &info, nullptr, &sampler));
            pools.samplers.emplace(std::make_pair(int(filter), repeat), sampler);
        }
    return {};
}

VkSampler vk_device::sampler_for(const sampler_desc& s) { return pools.samplers.at(std::make_pair(int(s.filter), s.repeat)); }

result<vk_target> vk_device::make_target(const render_target_desc& d) {
    const extent2d size = target_extent(d, default_target_size());
    vk_target t;
    t.desc = d;
    t.width = size.width, t.height = size.height, t.format = d.color_format;
    const VkFormat depth_format = vk_format(d.depth_format);
    if (d.has_depth) {
        VkFormatProperties props{};
        vkGetPhysicalDeviceFormatProperties(ctx.gpu, depth_format, &props);
        if (!(props.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT))
            return make_error(log_code::unsupported, "render target '" + d.name + "': " + ctx.gpu_props.deviceName +
                                                         " cannot draw into " + std::string(to_string(d.depth_format)));
    }
    const VkSampleCountFlagBits samples = VkSampleCountFlagBits(d.samples);
    if (d.samples > 1) {
        const VkSampleCountFlags can = ctx.gpu_props.limits.framebufferColorSampleCounts & ctx.gpu_props.limits.framebufferDepthSampleCounts;
        if (!(can & samples))
            return make_error(log_code::unsupported, "render target '" + d.name + "': " + ctx.gpu_props.deviceName + " cannot draw " +
                                                         std::to_string(d.samples) + " samples a pixel");
        // The passes draw into these; the colour resolves into the target's colour texture.
        auto ms_color = make_image(d.name + ".color_samples", t.width, t.height, 1, vk_format(d.color_format),
                                   VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, samples);
        if (!ms_color) return ms_color.err();
        t.ms_color = *ms_color;
        if (d.has_depth) {
            auto ms_depth = make_image(d.name + ".depth_samples", t.width, t.height, 1, depth_format,
                                       VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, samples);
            if (!ms_depth) {
                free_target_images(t);
                return ms_depth.err();
            }
            t.ms_depth = *ms_depth;
        }
    }
    // Both attachments may be sampled by later passes (the depth as a shadow map), and copied
    // (read_pixels, copy_depth).
    if (d.has_color) {
        auto color = make_image(d.name + ".color", t.width, t.height, 1, vk_format(d.color_format),
                                VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
        if (!color) {
            free_target_images(t);
            return color.err();
        }
        color->owned_by_target = true;
        t.color = pools.textures.insert(std::move(*color));
    }
    if (d.has_depth && d.samples == 1) {
        auto depth = make_image(d.name + ".depth", t.width, t.height, 1, depth_format,
                                VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                    VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
        if (!depth) {
            if (vk_image* c = pools.textures.get(t.color)) free_image(*c), pools.textures.erase(t.color);
            return depth.err();
        }
        depth->owned_by_target = true;
        t.depth = pools.textures.insert(std::move(*depth));
    }
    return t;
}

void vk_device::free_target_images(vk_target& t) {
    free_image(t.ms_color);
    free_image(t.ms_depth);
}

result<render_target_handle> vk_device::create_render_target(const render_target_desc& d) {
    if (status s = check_attachments(d); !s) return s.err();
    auto t = make_target(d);
    if (!t) return t.err();
    return pools.targets.insert(std::move(*t));
}

status vk_device::rebuild_target(vk_target& t) {
    auto made = make_target(t.desc);
    if (!made) return made.err();
    vk_target n = std::move(*made);
    for (auto [keep, fresh] : {std::pair{t.color, n.color}, std::pair{t.depth, n.depth}}) {
        vk_image* old = pools.textures.get(keep);
        if (!old) continue;
        free_image(*old);
        *old = *pools.textures.get(fresh);
        pools.textures.erase(fresh);
    }
    n.color = t.color;
    n.depth = t.depth;
    free_target_images(t);
    t = std::move(n);
    return {};
}

status vk_device::resize(std::uint32_t width, std::uint32_t height) {
    if (width == 0 || height == 0)
        return make_error(log_code::invalid_argument,
                          "vk: resize to " + std::to_string(width) + "x" + std::to_string(height) + ": a side is 0");
    if (frames.recording.open) return make_error(log_code::invalid_argument, "vk: resize inside a frame; resize between frames");
    (void)finish();  // nothing in flight may still use an image about to go
    pools.default_target.desc.width = width;
    pools.default_target.desc.height = height;
    status first = rebuild_target(pools.default_target);
    pools.targets.for_each([&](render_target_handle, vk_target& t) {
        if (t.desc.scale > 0.0f)
            if (status s = rebuild_target(t); !s && first.ok()) first = s;
    });
    // Descriptor sets hold image views: every block that samples a rebuilt texture needs them again.
    pools.parameters.for_each([&](parameter_block_handle, vk_parameters& p) { write_textures(p); });
    if (window_) window_->resize(width, height);  // the swapchain follows on the next acquire
    return first;
}

vk_target* vk_device::target_of(render_target_handle h) { return h.valid() ? pools.targets.get(h) : &pools.default_target; }

result<texture_handle> vk_device::target_texture(render_target_handle h) {
    const vk_target* t = target_of(h);
    if (!t) return not_live(pools.targets.state(h), "render target", h);
    return t->color;
}

result<texture_handle> vk_device::target_depth_texture(render_target_handle h) {
    const vk_target* t = target_of(h);
    if (!t) return not_live(pools.targets.state(h), "render target", h);
    return t->depth;
}

status vk_device::destroy(render_target_handle h) {
    vk_target* t = pools.targets.get(h);
    if (!t) return not_live(pools.targets.state(h), "render target", h);
    (void)finish();
    free_target_images(*t);
    for (texture_handle owned : {t->color, t->depth})
        if (vk_image* img = pools.textures.get(owned)) {
            free_image(*img);
            pools.textures.erase(owned);
        }
    pools.targets.erase(h);
    return {};
}

result<parameter_block_handle> vk_device::create_parameter_block(const parameter_block_desc& d) {
    vk_parameters p;
    p.textures = d.textures;
    // Every block has a uniform buffer, so the material layout is the same for all programs.
    auto ubo = make_buffer(d.name, parameter_block_desc::max_constants,
                           VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, host_memory);
    if (!ubo) return ubo.err();
    p.ubo = ubo->buffer;
    p.memory = ubo->memory;
    std::memset(p.memory.mapped, 0, parameter_block_desc::max_constants);
    if (!d.constants.empty()) std::memcpy(p.memory.mapped, d.constants.data(), d.constants.size());
    const VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO, nullptr, layouts.descriptor_pool, 1,
                                            &layouts.material_layout};
    if (VkResult r = vkAllocateDescriptorSets(ctx.device, &alloc, &p.set); r != VK_SUCCESS) {
        free_buffer(*ubo);
        return make_error(log_code::device_creation_failed, "parameter block '" + d.name + "': " + result_name(r));
    }
    ctx.name_object(VK_OBJECT_TYPE_DESCRIPTOR_SET, std::uint64_t(p.set), d.name);
    const VkDescriptorBufferInfo buffer_info{p.ubo, 0, parameter_block_desc::max_constants};
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = p.set;
    w.dstBinding = 0;
    w.descriptorCount = 1;
    w.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    w.pBufferInfo = &buffer_info;
    vkUpdateDescriptorSets(ctx.device, 1, &w, 0, nullptr);
    ++stats.vk.descriptor_writes;
    write_textures(p);
    return pools.parameters.insert(std::move(p));
}

void vk_device::write_textures(const vk_parameters& p) {
    // Every slot is written (unused ones with a blank texture): the set is complete whatever
    // program binds it, and no driver meets an empty descriptor.
    std::array<VkDescriptorImageInfo, max_textures> images{};
    std::array<VkWriteDescriptorSet, max_textures> writes{};
    for (std::uint32_t i = 0; i < max_textures; ++i) {
        const texture_binding t = i < p.textures.size() ? p.textures[i] : texture_binding{pools.blank_texture, {}};
        // A texture that is not live (the validating layer refuses it) reads as the blank one.
        const vk_image* img = pools.textures.get(t.texture);
        if (!img) img = pools.textures.get(pools.blank_texture);
        images[i] = {sampler_for(t.sampler), img->sampled_view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[i].dstSet = p.set;
        writes[i].dstBinding = 1 + i;
        writes[i].descriptorCount = 1;
        writes[i].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        writes[i].pImageInfo = &images[i];
    }
    vkUpdateDescriptorSets(ctx.device, max_textures, writes.data(), 0, nullptr);
    stats.vk.descriptor_writes += max_textures;
}

status vk_device::destroy(parameter_block_handle h) {
    vk_parameters* p = pools.parameters.get(h);
    if (!p) return not_live(pools.parameters.state(h), "parameter block", h);
    (void)finish();
    const VkResult freed = vkFreeDescriptorSets(ctx.device, layouts.descriptor_pool, 1, &p->set);
    vkDestroyBuffer(ctx.device, p->ubo, nullptr);
    ctx.memory->free(p->memory);
    pools.parameters.erase(h);
    return vk_check(freed, "vkFreeDescriptorSets");
}

}  // namespace pace::vk
