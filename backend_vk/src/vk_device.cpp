#include "vk_device.hpp"

#include <algorithm>
#include <cstring>

#include "pace/device/handle_error.hpp"
#include "pace/device/pass_constants.hpp"
#include "pace/vk/vk_backend.hpp"
#include "vk_recorder.hpp"

namespace pace::vk {

std::vector<std::string> list_devices(VkInstance instance);

result<std::unique_ptr<backend>> vk_device::create(const backend_options& options, const application_vulkan& app) {
    if (!options.context.empty() && options.context != "glfw")
        return make_error(log_code::invalid_argument, "vk: unknown context '" + options.context +
                                                          "'; available: glfw (a window), or none for offscreen");
    if ((app.surface || app.device) && !app.instance)
        return make_error(log_code::invalid_argument, "vk: the application's surface or device comes with its instance");
    if (app.device && (!app.physical_device || !app.queue))
        return make_error(log_code::invalid_argument, "vk: the application's device comes with its physical device and queue");
    if (app.instance && !options.context.empty())
        return make_error(log_code::invalid_argument, "vk: context 'glfw' opens Pace's own window; give the application's "
                                                      "surface instead, or no context");
    std::unique_ptr<vk_device> d(new vk_device(options, app));
    if (status s = d->init(); !s) return s.err();
    return std::unique_ptr<backend>(std::move(d));
}

void vk_device::name_object(VkObjectType type, std::uint64_t handle, const std::string& name) {
    if (!set_object_name_ || name.empty()) return;
    const VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT, nullptr, type, handle,
                                             name.c_str()};
    set_object_name_(device_handle_, &info);
}

status vk_device::init() {
    if (options_.context == "glfw") {
        auto w = vk_window::open(options_.width, options_.height);
        if (!w) return w.err();
        window_ = std::move(*w);
    } else if (app_.surface) {
        window_ = vk_window::on_surface(app_.surface, options_.width, options_.height);
    }
    if (app_.instance) {
        instance_ = app_.instance;  // the application's: its layers and extensions, not Pace's
    } else if (status s = create_instance(); !s) {
        return s;
    }
    if (window_ && options_.context == "glfw")
        if (status s = window_->create_surface(instance_); !s) return s;
    if (app_.device) {
        gpu_ = app_.physical_device;
        vkGetPhysicalDeviceProperties(gpu_, &gpu_props_);
        device_handle_ = app_.device;
        queue_family_ = app_.queue_family;
        queue_ = app_.queue;
        if (window_ && !window_->can_present(gpu_, queue_family_))
            return make_error(log_code::device_creation_failed, "vk: the application's queue family " +
                                                                    std::to_string(queue_family_) + " cannot present to its surface");
        std::uint32_t nq = 0;
        vkGetPhysicalDeviceQueueFamilyProperties(gpu_, &nq, nullptr);
        std::vector<VkQueueFamilyProperties> families(nq);
        vkGetPhysicalDeviceQueueFamilyProperties(gpu_, &nq, families.data());
        if (queue_family_ >= nq || !(families[queue_family_].queueFlags & VK_QUEUE_GRAPHICS_BIT))
            return make_error(log_code::device_creation_failed,
                              "vk: the application's queue family " + std::to_string(queue_family_) + " has no graphics queue");
        timestamps_ = options_.gpu_timers && families[queue_family_].timestampValidBits > 0;
    } else if (status s = create_device(); !s) {
        return s;
    }
    if (gpu_props_.apiVersion < VK_API_VERSION_1_3)
        return make_error(log_code::device_creation_failed, std::string("vk: ") + gpu_props_.deviceName + " does not support Vulkan 1.3");
    return init_device();
}

status vk_device::create_device() {
    if (status s = choose_device(); !s) return s;

    std::uint32_t nq = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(gpu_, &nq, nullptr);
    std::vector<VkQueueFamilyProperties> families(nq);
    vkGetPhysicalDeviceQueueFamilyProperties(gpu_, &nq, families.data());
    queue_family_ = UINT32_MAX;
    for (std::uint32_t i = 0; i < nq && queue_family_ == UINT32_MAX; ++i)
        if ((families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) && (!window_ || window_->can_present(gpu_, i))) queue_family_ = i;
    if (queue_family_ == UINT32_MAX)
        return make_error(log_code::device_creation_failed, std::string("vk: ") + gpu_props_.deviceName + " has no graphics queue");
    timestamps_ = options_.gpu_timers && families[queue_family_].timestampValidBits > 0;

    VkPhysicalDeviceVulkan13Features v13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceVulkan12Features v12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &v13};
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &v12};
    vkGetPhysicalDeviceFeatures2(gpu_, &features);
    if (!v13.dynamicRendering || !v13.synchronization2)
        return make_error(log_code::device_creation_failed,
                          std::string("vk: ") + gpu_props_.deviceName + " lacks dynamic rendering or synchronization2");
    // GPU work: multi-draw indirect with a count read from a buffer, and storage buffers pushed
    // per dispatch or draw (VK_KHR_push_descriptor).
    std::uint32_t n_ext = 0;
    vkEnumerateDeviceExtensionProperties(gpu_, nullptr, &n_ext, nullptr);
    std::vector<VkExtensionProperties> exts(n_ext);
    vkEnumerateDeviceExtensionProperties(gpu_, nullptr, &n_ext, exts.data());
    const bool push = std::any_of(exts.begin(), exts.end(), [](const VkExtensionProperties& e) {
        return std::strcmp(e.extensionName, VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME) == 0;
    });
    // SPIR-V 1.6 gives a compute shader's workgroup size as LocalSizeId, which maintenance4 allows.
    if (!features.features.multiDrawIndirect || !v12.drawIndirectCount || !push || !v13.maintenance4)
        return make_error(log_code::device_creation_failed,
                          std::string("vk: ") + gpu_props_.deviceName +
                              " lacks multiDrawIndirect, drawIndirectCount, maintenance4 or VK_KHR_push_descriptor");
    VkPhysicalDeviceVulkan13Features want13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    want13.dynamicRendering = VK_TRUE;
    want13.synchronization2 = VK_TRUE;
    want13.maintenance4 = VK_TRUE;
    VkPhysicalDeviceVulkan12Features want12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &want13};
    want12.drawIndirectCount = VK_TRUE;
    VkPhysicalDeviceFeatures2 want{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &want12};
    want.features.multiDrawIndirect = VK_TRUE;
    want.features.drawIndirectFirstInstance = features.features.drawIndirectFirstInstance;
    const float priority = 1.0f;
    const VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO, nullptr, 0, queue_family_, 1, &priority};
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &want};
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queue;
    std::vector<const char*> enabled{VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};
    if (window_) enabled.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    info.enabledExtensionCount = std::uint32_t(enabled.size());
    info.ppEnabledExtensionNames = enabled.data();
    if (VkResult r = vkCreateDevice(gpu_, &info, nullptr, &device_handle_); r != VK_SUCCESS)
        return make_error(log_code::device_creation_failed, "vk: vkCreateDevice failed: " + result_name(r));
    vkGetDeviceQueue(device_handle_, queue_family_, 0, &queue_);
    return {};
}

status vk_device::init_device() {
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 props2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
    vkGetPhysicalDeviceProperties2(gpu_, &props2);
    device_ = {gpu_props_.deviceName, std::string(driver.driverInfo) + ", Vulkan " +
                                          std::to_string(VK_API_VERSION_MAJOR(gpu_props_.apiVersion)) + "." +
                                          std::to_string(VK_API_VERSION_MINOR(gpu_props_.apiVersion)) + "." +
                                          std::to_string(VK_API_VERSION_PATCH(gpu_props_.apiVersion))};

    memory_ = std::make_unique<vk_memory>(gpu_, device_handle_);
    // Pace's own device has what GPU work needs (create_device); an application's says so.
    gpu_work_ = !app_.device || app_.gpu_work;
    if (gpu_work_)
        push_descriptors_ =
            reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(vkGetDeviceProcAddr(device_handle_, "vkCmdPushDescriptorSetKHR"));
    pass_recorder_.reset(new vk_recorder{*this});
    const VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO, nullptr,
                                       VK_COMMAND_POOL_CREATE_TRANSIENT_BIT, queue_family_};
    vkCreateCommandPool(device_handle_, &pool, nullptr, &upload_pool_);
    const VkPipelineCacheCreateInfo cache{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
    vkCreatePipelineCache(device_handle_, &cache, nullptr, &pipeline_cache_);
    if (status s = create_layouts(); !s) return s;

    auto ring = make_buffer("pace.pass_constants", pass_slot_size * frames_in_flight, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                            VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    if (!ring) return ring.err();
    pass_ring_ = *ring;
    const VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO, nullptr, descriptor_pool_, 1,
                                            &pass_layout_};
    vkAllocateDescriptorSets(device_handle_, &alloc, &pass_set_);
    const VkDescriptorBufferInfo pass_info{pass_ring_.buffer, 0, sizeof(pass_constants)};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = pass_set_;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC;
    write.pBufferInfo = &pass_info;
    vkUpdateDescriptorSets(device_handle_, 1, &write, 0, nullptr);
    ++vk_counts_.descriptor_writes;

    for (vk_frame& f : frames_) {
        const VkCommandPoolCreateInfo fp{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO, nullptr, 0, queue_family_};
        vkCreateCommandPool(device_handle_, &fp, nullptr, &f.pool);
        const VkCommandBufferAllocateInfo cb{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO, nullptr, f.pool,
                                             VK_COMMAND_BUFFER_LEVEL_PRIMARY, 1};
        vkAllocateCommandBuffers(device_handle_, &cb, &f.cmd);
        for (vk_worker& w : f.workers) vkCreateCommandPool(device_handle_, &fp, nullptr, &w.pool);
        const VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        vkCreateFence(device_handle_, &fence, nullptr, &f.fence);
        if (timestamps_) {
            const VkQueryPoolCreateInfo q{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO, nullptr, 0, VK_QUERY_TYPE_TIMESTAMP,
                                          max_timestamps, 0};
            vkCreateQueryPool(device_handle_, &q, nullptr, &f.queries);
        }
    }

    const std::uint8_t white[4] = {255, 255, 255, 255};
    auto blank = create_texture({.name = "pace.blank", .width = 1, .height = 1, .pixels = std::as_bytes(std::span(white))});
    if (!blank) return blank.err();
    blank_texture_ = *blank;

    if (window_) {
        if (status st = window_->create_swapchain(gpu_, device_handle_); !st) return st;
        const VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        for (VkSemaphore& sem : acquired_) vkCreateSemaphore(device_handle_, &si, nullptr, &sem);
    }

    render_target_desc d{.name = "pace.default_target", .width = options_.width, .height = options_.height};
    auto t = make_target(d);  // owned directly; its textures are in the texture pool
    if (!t) return t.err();
    default_target_ = std::move(*t);
    return {};
}

void vk_device::recorder_deleter::operator()(vk_recorder* r) const { delete r; }

vk_device::~vk_device() {
    const bool own_instance = !app_.instance, own_device = !app_.device;
    if (!device_handle_) {
        if (instance_ && own_instance) vkDestroyInstance(instance_, nullptr);
        return;
    }
    vkDeviceWaitIdle(device_handle_);
    if (window_) window_->destroy(instance_, device_handle_);
    for (VkSemaphore sem : acquired_)
        if (sem) vkDestroySemaphore(device_handle_, sem, nullptr);
    for (vk_frame& f : frames_) {
        vkDestroyCommandPool(device_handle_, f.pool, nullptr);
        for (vk_worker& w : f.workers) vkDestroyCommandPool(device_handle_, w.pool, nullptr);
        vkDestroyFence(device_handle_, f.fence, nullptr);
        if (f.queries) vkDestroyQueryPool(device_handle_, f.queries, nullptr);
        free_buffer(f.staging);
        for (vk_buffer& r : f.retired_staging) free_buffer(r);
    }
    free_buffer(readback_);
    for (vk_pipeline_object& p : pipeline_objects_) {
        for (auto& [k, v] : p.variants) vkDestroyPipeline(device_handle_, v, nullptr);
        if (p.compute) vkDestroyPipeline(device_handle_, p.compute, nullptr);
    }
    for (auto& [k, m] : modules_) vkDestroyShaderModule(device_handle_, m, nullptr);
    for (auto& [k, s] : samplers_) vkDestroySampler(device_handle_, s, nullptr);
    parameters_.for_each([&](parameter_block_handle, vk_parameters& p) {
        vkDestroyBuffer(device_handle_, p.ubo, nullptr);
        memory_->free(p.memory);
    });
    // Targets' colour and depth images are in the texture pool.
    textures_.for_each([&](texture_handle, vk_image& img) { free_image(img); });
    buffers_.for_each([&](buffer_handle, vk_buffer& b) { free_buffer(b); });
    free_buffer(pass_ring_);
    vkDestroyDescriptorPool(device_handle_, descriptor_pool_, nullptr);
    vkDestroyPipelineLayout(device_handle_, pipeline_layout_, nullptr);
    vkDestroyDescriptorSetLayout(device_handle_, pass_layout_, nullptr);
    vkDestroyDescriptorSetLayout(device_handle_, material_layout_, nullptr);
    vkDestroyDescriptorSetLayout(device_handle_, storage_layout_, nullptr);
    vkDestroyPipelineCache(device_handle_, pipeline_cache_, nullptr);
    vkDestroyCommandPool(device_handle_, upload_pool_, nullptr);
    memory_.reset();
    if (own_device) vkDestroyDevice(device_handle_, nullptr);
    if (!own_instance) return;  // the application's instance and device stay as they were
    if (messenger_) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(instance_, messenger_, nullptr);
    }
    vkDestroyInstance(instance_, nullptr);
}

status vk_device::submit_now(const std::function<void(VkCommandBuffer)>& record) {
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    const VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO, nullptr, upload_pool_,
                                            VK_COMMAND_BUFFER_LEVEL_PRIMARY, 1};
    vkAllocateCommandBuffers(device_handle_, &alloc, &cmd);
    const VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO, nullptr,
                                         VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT, nullptr};
    vkBeginCommandBuffer(cmd, &begin);
    ++vk_counts_.command_buffers;
    record(cmd);
    vkEndCommandBuffer(cmd);
    const VkCommandBufferSubmitInfo cb{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO, nullptr, cmd, 0};
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cb;
    VkFence fence = VK_NULL_HANDLE;
    const VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    vkCreateFence(device_handle_, &fi, nullptr, &fence);
    ++vk_counts_.submissions;
    VkResult r = vkQueueSubmit2(queue_, 1, &submit, fence);
    if (r == VK_SUCCESS) r = vkWaitForFences(device_handle_, 1, &fence, VK_TRUE, UINT64_MAX);
    vkDestroyFence(device_handle_, fence, nullptr);
    vkFreeCommandBuffers(device_handle_, upload_pool_, 1, &cmd);
    if (r != VK_SUCCESS) return make_error(log_code::backend_message, "vk: one-time submit failed: " + result_name(r));
    return {};
}

status vk_device::finish() {
    if (VkResult r = vkQueueWaitIdle(queue_); r != VK_SUCCESS)
        return make_error(log_code::backend_message, "vk: vkQueueWaitIdle: " + result_name(r));
    return {};
}

status vk_device::read_pixels_into(render_target_handle target, image_rgba8& into) {
    vk_target* t = target_of(target);
    if (!t) return make_error(targets_.state(target) == handle_state::stale ? log_code::stale_handle : log_code::invalid_handle,
                              "read_pixels: render target handle is not live");
    if (!t->color.valid()) return make_error(log_code::invalid_argument, "read_pixels: the target is depth-only");
    vk_image* color = textures_.get(t->color);
    if (!color) return make_error(log_code::stale_handle, "read_pixels: the target's colour image is gone");
    if (status s = finish(); !s) return s.err();
    const VkDeviceSize bytes = VkDeviceSize(t->width) * t->height * 4;
    auto staging = readback_buffer(bytes);
    if (!staging) return staging.err();
    const VkImageLayout was = color->layout == VK_IMAGE_LAYOUT_UNDEFINED ? VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL
                                                                        : color->layout;
    status s = submit_now([&](VkCommandBuffer cmd) {
        transition(cmd, *color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
        // Row 0 of the image is framebuffer y = 0, clip-space y = -1: Pace's memory order as is.
        const VkBufferImageCopy region{0, 0, 0, {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1}, {0, 0, 0}, {t->width, t->height, 1}};
        vkCmdCopyImageToBuffer(cmd, color->image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, (*staging)->buffer, 1, &region);
        transition(cmd, *color, was);
    });
    if (s) {
        into.width = t->width, into.height = t->height;
        into.pixels.resize(bytes);
        std::memcpy(into.pixels.data(), (*staging)->memory.mapped, bytes);
    }
    return s;
}

result<vk_buffer*> vk_device::readback_buffer(VkDeviceSize bytes) {
    if (readback_.buffer && readback_.size >= bytes) return &readback_;
    free_buffer(readback_);
    auto made = make_buffer("pace.readback", bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                            VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    if (!made) return made.err();
    readback_ = std::move(*made);
    return &readback_;
}

result<std::vector<std::byte>> vk_device::read_buffer(buffer_handle h, std::uint64_t offset, std::uint64_t size) {
    vk_buffer* b = buffers_.get(h);
    if (!b) return not_live(buffers_.state(h), "read_buffer", "buffer", h);
    auto range = read_range(b->name, b->size, offset, size);
    if (!range) return range.err();
    std::vector<std::byte> out(*range);
    if (status s = read_buffer_into(h, offset, out); !s) return s.err();
    return out;
}

status vk_device::read_buffer_into(buffer_handle h, std::uint64_t offset, std::span<std::byte> into) {
    vk_buffer* b = buffers_.get(h);
    if (!b) return not_live(buffers_.state(h), "read_buffer", "buffer", h);
    auto range = read_range(b->name, b->size, offset, into.size());
    if (!range) return range.err();
    const std::uint64_t n = into.size();
    if (status s = finish(); !s) return s;
    if (n == 0) return {};
    if (b->memory.mapped) {  // host-visible: the device's writes are there once it is idle
        std::memcpy(into.data(), b->memory.mapped + ring_base(*b) + offset, n);
        return {};
    }
    auto staging = readback_buffer(n);
    if (!staging) return staging.err();
    const status s = submit_now([&](VkCommandBuffer cmd) {
        const VkBufferCopy region{offset, 0, n};
        vkCmdCopyBuffer(cmd, b->buffer, (*staging)->buffer, 1, &region);
    });
    if (s) std::memcpy(into.data(), (*staging)->memory.mapped, n);
    return s;
}

backend_counters vk_device::counters() const {
    backend_counters c = counters_;
    c.warnings = warnings_;
    return c;
}

std::vector<named_count> vk_device::details() const {
    return {{"command_buffers", vk_counts_.command_buffers},
            {"submissions", vk_counts_.submissions},
            {"pipeline_binds", vk_counts_.pipeline_binds},
            {"descriptor_binds", vk_counts_.descriptor_binds},
            {"descriptor_writes", vk_counts_.descriptor_writes},
            {"dispatches", vk_counts_.dispatches},
            {"indirect_draw_commands", vk_counts_.indirect_draws}};
}

std::vector<std::string> probe_devices() {
    const VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO, nullptr, "pace", 1, "pace", 1, VK_API_VERSION_1_3};
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    VkInstance instance = VK_NULL_HANDLE;
    if (VkResult r = vkCreateInstance(&info, nullptr, &instance); r != VK_SUCCESS)
        return {"unavailable: no Vulkan driver (" + result_name(r) + ")"};
    std::vector<std::string> lines;
    for (const std::string& d : list_devices(instance)) lines.push_back("device " + d);
    if (lines.empty()) lines.push_back("unavailable: no Vulkan device");
    vkDestroyInstance(instance, nullptr);
    return lines;
}

void* glfw_window(backend& b) {
    auto* d = dynamic_cast<vk_device*>(&innermost(b));
    return d && d->window() ? d->window()->native() : nullptr;
}

std::uint64_t swapchains_built(backend& b) {
    auto* d = dynamic_cast<vk_device*>(&innermost(b));
    return d && d->window() ? d->window()->swapchains_built() : 0;
}

void register_vk_backend() {
    register_backend({"vk", "Vulkan 1.3 (offscreen, or context glfw for a window; a device by index or name)",
                      [](const backend_options& o) { return vk_device::create(o, {}); }, probe_devices,
                      [](const backend_options& o) { return o.context == "glfw"; }});
}

result<std::unique_ptr<backend>> make_vk_backend(const backend_options& options) { return vk_device::create(options, {}); }

result<std::unique_ptr<backend>> make_vk_backend_on(const backend_options& options, const application_vulkan& app) {
    if (!app.instance) return make_error(log_code::invalid_argument, "vk: make_vk_backend_on needs the application's instance");
    return vk_device::create(options, app);
}

extent2d vk_device::default_target_size() const { return {default_target_.width, default_target_.height}; }
std::vector<gpu_pass_time> vk_device::gpu_times() { return latest_times_; }

}  // namespace pace::vk
