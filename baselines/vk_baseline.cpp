// The Vulkan baselines: raw Vulkan 1.3 through the loader (dynamic rendering, synchronization2),
// sharing nothing with the vk backend but the conventions (docs/design.md): depth 0..1, clockwise
// front faces in memory order, RGBA8 colour and D32 depth, no Y flip. One frame at a time: each
// render records, submits and waits on a fence, as the GL baselines end with glFinish.
#include <vulkan/vulkan.h>

#include <cstring>
#include <vector>

#include "baseline.hpp"
#include "pace/scenes/pacemark_scene.hpp"
#include "vk_baseline_shaders.hpp"

namespace pace::baselines {

namespace {

constexpr VkFormat color_format = VK_FORMAT_R8G8B8A8_UNORM;
constexpr VkFormat depth_format = VK_FORMAT_D32_SFLOAT;

struct push_ideal {
    glm::mat4 view_projection;
    glm::vec4 color;
};
struct push_naive {
    glm::mat4 model;
    glm::vec4 color;
};
static_assert(sizeof(push_ideal) == 80 && sizeof(push_naive) == 80, "the shaders read the colour at byte 64");

error vk_error(const std::string& what, VkResult r) {
    return {log_code::device_creation_failed, "vk baseline: " + what + " failed (VkResult " + std::to_string(int(r)) + ")"};
}

VKAPI_ATTR VkBool32 VKAPI_CALL count_errors(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                            VkDebugUtilsMessageTypeFlagsEXT, const VkDebugUtilsMessengerCallbackDataEXT* data,
                                            void* user) {
    if (severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
        ++*static_cast<std::uint64_t*>(user);
        log(log_level::error, log_code::backend_message, std::string("vk baseline validation: ") + data->pMessage);
    }
    return VK_FALSE;
}

struct buffer {
    VkBuffer handle = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    void* mapped = nullptr;
};

struct image {
    VkImage handle = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
};

class vk_baseline final : public baseline {
public:
    vk_baseline(mode m, const config& c) : mode_(m), config_(c), crowd_(c.instances, c.width, c.height) {}

    ~vk_baseline() override {
        if (device_) {
            vkDeviceWaitIdle(device_);
            for (buffer* b : {&vertices_, &indices_, &instances_, &frame_ubo_, &readback_}) {
                vkDestroyBuffer(device_, b->handle, nullptr);
                vkFreeMemory(device_, b->memory, nullptr);
            }
            for (image* i : {&color_, &depth_}) {
                vkDestroyImageView(device_, i->view, nullptr);
                vkDestroyImage(device_, i->handle, nullptr);
                vkFreeMemory(device_, i->memory, nullptr);
            }
            vkDestroyPipeline(device_, pipeline_, nullptr);
            vkDestroyPipelineLayout(device_, layout_, nullptr);
            vkDestroyDescriptorPool(device_, descriptors_, nullptr);
            vkDestroyDescriptorSetLayout(device_, set_layout_, nullptr);
            vkDestroyFence(device_, fence_, nullptr);
            vkDestroyCommandPool(device_, pool_, nullptr);
            vkDestroyDevice(device_, nullptr);
        }
        if (messenger_) {
            auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
                vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
            if (destroy) destroy(instance_, messenger_, nullptr);
        }
        if (instance_) vkDestroyInstance(instance_, nullptr);
    }

    status init() {
        if (status s = create_instance(); !s) return s;
        if (status s = create_device(); !s) return s;
        if (status s = create_targets(); !s) return s;
        if (status s = create_buffers(); !s) return s;
        return create_pipeline();
    }

    status render(std::uint64_t frame) override {
        const std::vector<glm::mat4>& visible = crowd_.cull(frame);
        visible_ = std::uint32_t(visible.size());
        const glm::mat4& vp = crowd_.view_projection();
        if (mode_ == mode::ideal) std::memcpy(instances_.mapped, visible.data(), visible.size() * sizeof(glm::mat4));
        else std::memcpy(frame_ubo_.mapped, &vp, sizeof vp);

        vkResetCommandPool(device_, pool_, 0);
        const VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO, nullptr,
                                             VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT, nullptr};
        vkBeginCommandBuffer(cmd_, &begin);
        // The previous frame's writes (and its read-back copy) finish before this frame clears.
        VkImageMemoryBarrier2 to_attachment[2] = {
            barrier(color_.handle, VK_IMAGE_ASPECT_COLOR_BIT,
                    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL),
            barrier(depth_.handle, VK_IMAGE_ASPECT_DEPTH_BIT,
                    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                    VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL)};
        pipeline_barrier(to_attachment, 2);

        VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        color.imageView = color_.view;
        color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        color.clearValue.color = {{0.1f, 0.1f, 0.1f, 1.0f}};
        VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        depth.imageView = depth_.view;
        depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
        depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
        depth.clearValue.depthStencil = {1.0f, 0};
        VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
        rendering.renderArea = {{0, 0}, {config_.width, config_.height}};
        rendering.layerCount = 1;
        rendering.colorAttachmentCount = 1;
        rendering.pColorAttachments = &color;
        rendering.pDepthAttachment = &depth;
        vkCmdBeginRendering(cmd_, &rendering);

        const VkViewport viewport{0.0f, 0.0f, float(config_.width), float(config_.height), 0.0f, 1.0f};
        const VkRect2D scissor{{0, 0}, {config_.width, config_.height}};
        vkCmdSetViewport(cmd_, 0, 1, &viewport);
        vkCmdSetScissor(cmd_, 0, 1, &scissor);
        vkCmdBindPipeline(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
        const VkDeviceSize zero = 0;
        vkCmdBindVertexBuffers(cmd_, 0, 1, &vertices_.handle, &zero);
        vkCmdBindIndexBuffer(cmd_, indices_.handle, 0, VK_INDEX_TYPE_UINT32);
        draws_ = 0;
        const VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
        if (mode_ == mode::ideal) {
            vkCmdBindVertexBuffers(cmd_, 1, 1, &instances_.handle, &zero);
            for (std::uint32_t face = 0; face < 6; ++face) {
                const push_ideal pc{vp, pacemark::face_color(face)};
                vkCmdPushConstants(cmd_, layout_, stages, 0, sizeof pc, &pc);
                vkCmdDrawIndexed(cmd_, 6, visible_, face * 6, 0, 0);
                ++draws_;
            }
        } else {
            vkCmdBindDescriptorSets(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &frame_set_, 0, nullptr);
            for (const glm::mat4& m : visible) {
                vkCmdPushConstants(cmd_, layout_, stages, 0, sizeof(glm::mat4), &m);
                for (std::uint32_t face = 0; face < 6; ++face) {
                    const glm::vec4 c = pacemark::face_color(face);
                    vkCmdPushConstants(cmd_, layout_, stages, offsetof(push_naive, color), sizeof c, &c);
                    vkCmdDrawIndexed(cmd_, 6, 1, face * 6, 0, 0);
                    ++draws_;
                }
            }
        }
        vkCmdEndRendering(cmd_);
        vkEndCommandBuffer(cmd_);
        return submit_and_wait();
    }

    result<image_rgba8> read_pixels() override {
        vkResetCommandPool(device_, pool_, 0);
        const VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO, nullptr,
                                             VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT, nullptr};
        vkBeginCommandBuffer(cmd_, &begin);
        VkImageMemoryBarrier2 to_copy = barrier(
            color_.handle, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
            VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
            VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
        pipeline_barrier(&to_copy, 1);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {config_.width, config_.height, 1};
        vkCmdCopyImageToBuffer(cmd_, color_.handle, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.handle, 1, &region);
        // The copy's result becomes visible to the host reading the mapped buffer after the fence.
        VkMemoryBarrier2 to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
        to_host.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
        to_host.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        to_host.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
        to_host.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
        VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        dep.memoryBarrierCount = 1;
        dep.pMemoryBarriers = &to_host;
        vkCmdPipelineBarrier2(cmd_, &dep);
        vkEndCommandBuffer(cmd_);
        if (status s = submit_and_wait(); !s) return s.err();
        const std::size_t bytes = std::size_t(config_.width) * config_.height * 4;
        image_rgba8 img{config_.width, config_.height, std::vector<std::uint8_t>(bytes)};
        std::memcpy(img.pixels.data(), readback_.mapped, bytes);
        return img;
    }

    std::uint32_t visible_instances() const override { return visible_; }
    std::uint32_t draw_calls() const override { return draws_; }
    std::uint64_t api_errors() const override { return errors_; }

private:
    status create_instance() {
        const VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO, nullptr, "pace-baseline", 1, "none", 1,
                                    VK_API_VERSION_1_3};
        std::vector<const char*> layers, extensions;
        VkDebugUtilsMessengerCreateInfoEXT messenger{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
        messenger.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
        messenger.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
        messenger.pfnUserCallback = count_errors;
        messenger.pUserData = &errors_;
        if (config_.validation) {
            layers.push_back("VK_LAYER_KHRONOS_validation");
            extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
        }
        VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
        info.pNext = config_.validation ? &messenger : nullptr;
        info.pApplicationInfo = &app;
        info.enabledLayerCount = std::uint32_t(layers.size());
        info.ppEnabledLayerNames = layers.data();
        info.enabledExtensionCount = std::uint32_t(extensions.size());
        info.ppEnabledExtensionNames = extensions.data();
        if (VkResult r = vkCreateInstance(&info, nullptr, &instance_); r != VK_SUCCESS) {
            instance_ = VK_NULL_HANDLE;
            if (r == VK_ERROR_LAYER_NOT_PRESENT)
                return make_error(log_code::device_creation_failed,
                                  "vk baseline: validation asked for but VK_LAYER_KHRONOS_validation is not installed");
            return vk_error("vkCreateInstance (is a Vulkan 1.3 driver such as lavapipe installed?)", r);
        }
        if (config_.validation) {
            auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
                vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
            if (create) create(instance_, &messenger, nullptr, &messenger_);
        }
        return {};
    }

    // The device the vk backend would pick: --device by index or name, else the first Vulkan 1.3
    // device, preferring discrete, then integrated, virtual and CPU devices.
    status choose_gpu() {
        std::uint32_t n = 0;
        vkEnumeratePhysicalDevices(instance_, &n, nullptr);
        std::vector<VkPhysicalDevice> gpus(n);
        vkEnumeratePhysicalDevices(instance_, &n, gpus.data());
        auto rank = [](VkPhysicalDeviceType t) {
            switch (t) {
                case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
                case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
                case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
                case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
                default: return 4;
            }
        };
        int best = -1, best_rank = 99;
        for (std::uint32_t i = 0; i < n; ++i) {
            VkPhysicalDeviceProperties p;
            vkGetPhysicalDeviceProperties(gpus[i], &p);
            if (p.apiVersion < VK_API_VERSION_1_3) continue;
            if (!config_.device.empty()) {
                const bool by_index = config_.device == std::to_string(i);
                if (by_index || std::strstr(p.deviceName, config_.device.c_str())) best = int(i);
                continue;
            }
            if (rank(p.deviceType) < best_rank) best = int(i), best_rank = rank(p.deviceType);
        }
        if (best < 0)
            return make_error(config_.device.empty() ? log_code::device_creation_failed : log_code::invalid_argument,
                              config_.device.empty() ? "vk baseline: no Vulkan 1.3 device"
                                                     : "vk baseline: no Vulkan 1.3 device '" + config_.device + "'");
        gpu_ = gpus[std::size_t(best)];
        vkGetPhysicalDeviceMemoryProperties(gpu_, &memory_props_);
        return {};
    }

    status create_device() {
        if (status s = choose_gpu(); !s) return s;
        std::uint32_t nq = 0;
        vkGetPhysicalDeviceQueueFamilyProperties(gpu_, &nq, nullptr);
        std::vector<VkQueueFamilyProperties> families(nq);
        vkGetPhysicalDeviceQueueFamilyProperties(gpu_, &nq, families.data());
        std::uint32_t family = UINT32_MAX;
        for (std::uint32_t i = 0; i < nq && family == UINT32_MAX; ++i)
            if (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) family = i;
        if (family == UINT32_MAX) return make_error(log_code::device_creation_failed, "vk baseline: no graphics queue");

        VkPhysicalDeviceVulkan13Features v13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
        v13.dynamicRendering = VK_TRUE;
        v13.synchronization2 = VK_TRUE;
        const float priority = 1.0f;
        const VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO, nullptr, 0, family, 1, &priority};
        VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &v13};
        info.queueCreateInfoCount = 1;
        info.pQueueCreateInfos = &queue;
        if (VkResult r = vkCreateDevice(gpu_, &info, nullptr, &device_); r != VK_SUCCESS) {
            device_ = VK_NULL_HANDLE;
            return vk_error("vkCreateDevice", r);
        }
        vkGetDeviceQueue(device_, family, 0, &queue_);
        const VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO, nullptr, 0, family};
        vkCreateCommandPool(device_, &pool, nullptr, &pool_);
        const VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO, nullptr, pool_,
                                                VK_COMMAND_BUFFER_LEVEL_PRIMARY, 1};
        vkAllocateCommandBuffers(device_, &alloc, &cmd_);
        const VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        vkCreateFence(device_, &fence, nullptr, &fence_);
        return {};
    }

    result<VkDeviceMemory> allocate(const VkMemoryRequirements& req, VkMemoryPropertyFlags want) {
        for (std::uint32_t t = 0; t < memory_props_.memoryTypeCount; ++t) {
            if (!(req.memoryTypeBits & (1u << t)) || (memory_props_.memoryTypes[t].propertyFlags & want) != want) continue;
            const VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, nullptr, req.size, t};
            VkDeviceMemory memory = VK_NULL_HANDLE;
            if (VkResult r = vkAllocateMemory(device_, &info, nullptr, &memory); r != VK_SUCCESS)
                return vk_error("vkAllocateMemory", r);
            return memory;
        }
        return make_error(log_code::device_creation_failed, "vk baseline: no memory type fits");
    }

    status make_image(image& img, VkFormat format, VkImageUsageFlags usage, VkImageAspectFlags aspect) {
        VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
        info.imageType = VK_IMAGE_TYPE_2D;
        info.format = format;
        info.extent = {config_.width, config_.height, 1};
        info.mipLevels = info.arrayLayers = 1;
        info.samples = VK_SAMPLE_COUNT_1_BIT;
        info.tiling = VK_IMAGE_TILING_OPTIMAL;
        info.usage = usage;
        if (VkResult r = vkCreateImage(device_, &info, nullptr, &img.handle); r != VK_SUCCESS) return vk_error("vkCreateImage", r);
        VkMemoryRequirements req;
        vkGetImageMemoryRequirements(device_, img.handle, &req);
        auto memory = allocate(req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
        if (!memory) return memory.err();
        img.memory = *memory;
        vkBindImageMemory(device_, img.handle, img.memory, 0);
        VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        view.image = img.handle;
        view.viewType = VK_IMAGE_VIEW_TYPE_2D;
        view.format = format;
        view.subresourceRange = {aspect, 0, 1, 0, 1};
        if (VkResult r = vkCreateImageView(device_, &view, nullptr, &img.view); r != VK_SUCCESS)
            return vk_error("vkCreateImageView", r);
        return {};
    }

    status create_targets() {
        if (status s = make_image(color_, color_format, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                  VK_IMAGE_ASPECT_COLOR_BIT);
            !s)
            return s;
        return make_image(depth_, depth_format, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_IMAGE_ASPECT_DEPTH_BIT);
    }

    // Host-visible, coherent and mapped: the baselines write transforms straight into it.
    status make_buffer(buffer& b, VkDeviceSize size, VkBufferUsageFlags usage, const void* data = nullptr) {
        const VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO, nullptr, 0, size, usage, VK_SHARING_MODE_EXCLUSIVE};
        if (VkResult r = vkCreateBuffer(device_, &info, nullptr, &b.handle); r != VK_SUCCESS) return vk_error("vkCreateBuffer", r);
        VkMemoryRequirements req;
        vkGetBufferMemoryRequirements(device_, b.handle, &req);
        auto memory = allocate(req, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
        if (!memory) return memory.err();
        b.memory = *memory;
        vkBindBufferMemory(device_, b.handle, b.memory, 0);
        vkMapMemory(device_, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped);
        if (data) std::memcpy(b.mapped, data, size);
        return {};
    }

    status create_buffers() {
        const mesh_data box = pacemark::make_box();
        status s = make_buffer(vertices_, box.positions.size() * sizeof(glm::vec3), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                               box.positions.data());
        if (s) s = make_buffer(indices_, box.indices.size() * 4, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, box.indices.data());
        if (s && mode_ == mode::ideal)
            s = make_buffer(instances_, sizeof(glm::mat4) * config_.instances, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
        if (s && mode_ == mode::naive) s = make_buffer(frame_ubo_, sizeof(glm::mat4), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
        if (s) s = make_buffer(readback_, VkDeviceSize(config_.width) * config_.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
        return s;
    }

    status create_pipeline() {
        const VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
        const VkPushConstantRange push{stages, 0, 80};
        VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
        layout.pushConstantRangeCount = 1;
        layout.pPushConstantRanges = &push;
        if (mode_ == mode::naive) {
            const VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT,
                                                       nullptr};
            const VkDescriptorSetLayoutCreateInfo set{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO, nullptr, 0, 1,
                                                      &binding};
            vkCreateDescriptorSetLayout(device_, &set, nullptr, &set_layout_);
            const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1};
            const VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO, nullptr, 0, 1, 1, &size};
            vkCreateDescriptorPool(device_, &pool, nullptr, &descriptors_);
            const VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO, nullptr, descriptors_, 1,
                                                    &set_layout_};
            vkAllocateDescriptorSets(device_, &alloc, &frame_set_);
            const VkDescriptorBufferInfo ubo{frame_ubo_.handle, 0, sizeof(glm::mat4)};
            VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
            write.dstSet = frame_set_;
            write.descriptorCount = 1;
            write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
            write.pBufferInfo = &ubo;
            vkUpdateDescriptorSets(device_, 1, &write, 0, nullptr);
            layout.setLayoutCount = 1;
            layout.pSetLayouts = &set_layout_;
        }
        if (VkResult r = vkCreatePipelineLayout(device_, &layout, nullptr, &layout_); r != VK_SUCCESS)
            return vk_error("vkCreatePipelineLayout", r);

        const std::span<const std::uint32_t> vs = mode_ == mode::ideal ? std::span<const std::uint32_t>(vk_ideal_vert)
                                                                       : std::span<const std::uint32_t>(vk_naive_vert);
        VkShaderModule modules[2] = {};
        const std::span<const std::uint32_t> code[2] = {vs, std::span<const std::uint32_t>(vk_flat_frag)};
        for (int i = 0; i < 2; ++i) {
            const VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO, nullptr, 0, code[i].size_bytes(),
                                                code[i].data()};
            vkCreateShaderModule(device_, &info, nullptr, &modules[i]);
        }
        VkPipelineShaderStageCreateInfo shader_stages[2] = {
            {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_VERTEX_BIT, modules[0], "main"},
            {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_FRAGMENT_BIT, modules[1], "main"}};

        std::vector<VkVertexInputBindingDescription> bindings = {{0, sizeof(glm::vec3), VK_VERTEX_INPUT_RATE_VERTEX}};
        std::vector<VkVertexInputAttributeDescription> attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}};
        if (mode_ == mode::ideal) {
            bindings.push_back({1, sizeof(glm::mat4), VK_VERTEX_INPUT_RATE_INSTANCE});
            for (std::uint32_t c = 0; c < 4; ++c) attributes.push_back({4 + c, 1, VK_FORMAT_R32G32B32A32_SFLOAT, c * 16});
        }
        VkPipelineVertexInputStateCreateInfo input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
        input.vertexBindingDescriptionCount = std::uint32_t(bindings.size());
        input.pVertexBindingDescriptions = bindings.data();
        input.vertexAttributeDescriptionCount = std::uint32_t(attributes.size());
        input.pVertexAttributeDescriptions = attributes.data();
        VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
        assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
        VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
        viewport.viewportCount = viewport.scissorCount = 1;
        VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
        raster.polygonMode = VK_POLYGON_MODE_FILL;
        raster.cullMode = VK_CULL_MODE_BACK_BIT;
        raster.frontFace = VK_FRONT_FACE_CLOCKWISE;  // GL's counter-clockwise, seen in memory order
        raster.lineWidth = 1.0f;
        VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
        multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
        VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
        depth.depthTestEnable = depth.depthWriteEnable = VK_TRUE;
        depth.depthCompareOp = VK_COMPARE_OP_LESS;
        VkPipelineColorBlendAttachmentState blend_attachment{};
        blend_attachment.colorWriteMask = 0xf;
        VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
        blend.attachmentCount = 1;
        blend.pAttachments = &blend_attachment;
        const VkDynamicState dynamic_states[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
        VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
        dynamic.dynamicStateCount = 2;
        dynamic.pDynamicStates = dynamic_states;
        VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
        rendering.colorAttachmentCount = 1;
        rendering.pColorAttachmentFormats = &color_format;
        rendering.depthAttachmentFormat = depth_format;

        VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &rendering};
        info.stageCount = 2;
        info.pStages = shader_stages;
        info.pVertexInputState = &input;
        info.pInputAssemblyState = &assembly;
        info.pViewportState = &viewport;
        info.pRasterizationState = &raster;
        info.pMultisampleState = &multisample;
        info.pDepthStencilState = &depth;
        info.pColorBlendState = &blend;
        info.pDynamicState = &dynamic;
        info.layout = layout_;
        const VkResult r = vkCreateGraphicsPipelines(device_, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline_);
        for (VkShaderModule m : modules) vkDestroyShaderModule(device_, m, nullptr);
        if (r != VK_SUCCESS) return vk_error("vkCreateGraphicsPipelines", r);
        return {};
    }

    static VkImageMemoryBarrier2 barrier(VkImage img, VkImageAspectFlags aspect, VkPipelineStageFlags2 src_stage,
                                         VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access,
                                         VkImageLayout from, VkImageLayout to) {
        VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
        b.srcStageMask = src_stage;
        b.srcAccessMask = src_access;
        b.dstStageMask = dst_stage;
        b.dstAccessMask = dst_access;
        b.oldLayout = from;
        b.newLayout = to;
        b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        b.image = img;
        b.subresourceRange = {aspect, 0, 1, 0, 1};
        return b;
    }

    void pipeline_barrier(const VkImageMemoryBarrier2* barriers, std::uint32_t count) {
        VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        dep.imageMemoryBarrierCount = count;
        dep.pImageMemoryBarriers = barriers;
        vkCmdPipelineBarrier2(cmd_, &dep);
    }

    status submit_and_wait() {
        VkCommandBufferSubmitInfo buffer_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
        buffer_info.commandBuffer = cmd_;
        VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
        submit.commandBufferInfoCount = 1;
        submit.pCommandBufferInfos = &buffer_info;
        if (VkResult r = vkQueueSubmit2(queue_, 1, &submit, fence_); r != VK_SUCCESS) return vk_error("vkQueueSubmit2", r);
        vkWaitForFences(device_, 1, &fence_, VK_TRUE, UINT64_MAX);
        vkResetFences(device_, 1, &fence_);
        return {};
    }

    mode mode_;
    config config_;
    crowd crowd_;
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice gpu_ = VK_NULL_HANDLE;
    VkPhysicalDeviceMemoryProperties memory_props_{};
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    VkCommandPool pool_ = VK_NULL_HANDLE;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
    image color_, depth_;
    buffer vertices_, indices_, instances_, frame_ubo_, readback_;
    VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
    VkDescriptorPool descriptors_ = VK_NULL_HANDLE;
    VkDescriptorSet frame_set_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    std::uint32_t visible_ = 0;
    std::uint32_t draws_ = 0;
    std::uint64_t errors_ = 0;
};

}  // namespace

result<std::unique_ptr<baseline>> make_vk_baseline(mode m, const config& c) {
    auto b = std::make_unique<vk_baseline>(m, c);
    if (status s = b->init(); !s) return s.err();
    return std::unique_ptr<baseline>(std::move(b));
}

}  // namespace pace::baselines
