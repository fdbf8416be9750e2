#include "vk_device.hpp"

#include <algorithm>
#include <cstring>

#include "pace/device/handle_error.hpp"
#include "pace/device/pass_constants.hpp"
#include "pace/device/rasterizer_memory.hpp"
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

void vk_context::name_object(VkObjectType type, std::uint64_t handle, const std::string& name) const {
    if (!set_object_name || name.empty()) return;
    const VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT, nullptr, type, handle,
                                             name.c_str()};
    set_object_name(device, &info);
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
        ctx.instance = app_.instance;  // the application's: its layers and extensions, not Pace's
    } else if (status s = create_instance(); !s) {
        return s;
    }
    if (window_ && options_.context == "glfw")
        if (status s = window_->create_surface(ctx.instance); !s) return s;
    if (app_.device) {
        ctx.gpu = app_.physical_device;
        vkGetPhysicalDeviceProperties(ctx.gpu, &ctx.gpu_props);
        ctx.device = app_.device;
        ctx.queue_family = app_.queue_family;
        ctx.queue = app_.queue;
        if (window_ && !window_->can_present(ctx.gpu, ctx.queue_family))
            return make_error(log_code::device_creation_failed, "vk: the application's queue family " +
                                                                    std::to_string(ctx.queue_family) + " cannot present to its surface");
        std::uint32_t nq = 0;
        vkGetPhysicalDeviceQueueFamilyProperties(ctx.gpu, &nq, nullptr);
        std::vector<VkQueueFamilyProperties> families(nq);
        vkGetPhysicalDeviceQueueFamilyProperties(ctx.gpu, &nq, families.data());
        if (ctx.queue_family >= nq || !(families[ctx.queue_family].queueFlags & VK_QUEUE_GRAPHICS_BIT))
            return make_error(log_code::device_creation_failed,
                              "vk: the application's queue family " + std::to_string(ctx.queue_family) + " has no graphics queue");
        ctx.timestamps = options_.gpu_timers && families[ctx.queue_family].timestampValidBits > 0;
    } else if (status s = create_device(); !s) {
        return s;
    }
    if (ctx.gpu_props.apiVersion < VK_API_VERSION_1_3)
        return make_error(log_code::device_creation_failed, std::string("vk: ") + ctx.gpu_props.deviceName + " does not support Vulkan 1.3");
    return init_device();
}

status vk_device::create_device() {
    if (status s = choose_device(); !s) return s;

    std::uint32_t nq = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(ctx.gpu, &nq, nullptr);
    std::vector<VkQueueFamilyProperties> families(nq);
    vkGetPhysicalDeviceQueueFamilyProperties(ctx.gpu, &nq, families.data());
    ctx.queue_family = UINT32_MAX;
    for (std::uint32_t i = 0; i < nq && ctx.queue_family == UINT32_MAX; ++i)
        if ((families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) && (!window_ || window_->can_present(ctx.gpu, i))) ctx.queue_family = i;
    if (ctx.queue_family == UINT32_MAX)
        return make_error(log_code::device_creation_failed, std::string("vk: ") + ctx.gpu_props.deviceName + " has no graphics queue");
    ctx.timestamps = options_.gpu_timers && families[ctx.queue_family].timestampValidBits > 0;

    VkPhysicalDeviceVulkan13Features v13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceVulkan12Features v12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &v13};
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &v12};
    vkGetPhysicalDeviceFeatures2(ctx.gpu, &features);
    if (!v13.dynamicRendering || !v13.synchronization2)
        return make_error(log_code::device_creation_failed,
                          std::string("vk: ") + ctx.gpu_props.deviceName + " lacks dynamic rendering or synchronization2");
    // GPU work: multi-draw indirect with a count read from a buffer, and storage buffers pushed
    // per dispatch or draw (VK_KHR_push_descriptor).
    std::uint32_t n_ext = 0;
    PACE_VK_TRY(vkEnumerateDeviceExtensionProperties(ctx.gpu, nullptr, &n_ext, nullptr));
    std::vector<VkExtensionProperties> exts(n_ext);
    PACE_VK_TRY(vkEnumerateDeviceExtensionProperties(ctx.gpu, nullptr, &n_ext, exts.data()));
    const bool push = std::any_of(exts.begin(), exts.end(), [](const VkExtensionProperties& e) {
        return std::strcmp(e.extensionName, VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME) == 0;
    });
    // SPIR-V 1.6 gives a compute shader's workgroup size as LocalSizeId, which maintenance4 allows.
    if (!features.features.multiDrawIndirect || !v12.drawIndirectCount || !push || !v13.maintenance4)
        return make_error(log_code::device_creation_failed,
                          std::string("vk: ") + ctx.gpu_props.deviceName +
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
    const VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO, nullptr, 0, ctx.queue_family, 1, &priority};
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &want};
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queue;
    std::vector<const char*> enabled{VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};
    if (window_) enabled.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    info.enabledExtensionCount = std::uint32_t(enabled.size());
    info.ppEnabledExtensionNames = enabled.data();
    if (VkResult r = vkCreateDevice(ctx.gpu, &info, nullptr, &ctx.device); r != VK_SUCCESS)
        return make_error(log_code::device_creation_failed, "vk: vkCreateDevice failed: " + result_name(r));
    vkGetDeviceQueue(ctx.device, ctx.queue_family, 0, &ctx.queue);
    return {};
}

status vk_device::init_device() {
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 props2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
    vkGetPhysicalDeviceProperties2(ctx.gpu, &props2);
    device_ = {ctx.gpu_props.deviceName, std::string(driver.driverInfo) + ", Vulkan " +
                                          std::to_string(VK_API_VERSION_MAJOR(ctx.gpu_props.apiVersion)) + "." +
                                          std::to_string(VK_API_VERSION_MINOR(ctx.gpu_props.apiVersion)) + "." +
                                          std::to_string(VK_API_VERSION_PATCH(ctx.gpu_props.apiVersion))};
    if (options_.keep_rasterizer_memory) (void)keep_rasterizer_memory(device_.name);

    ctx.memory = std::make_unique<vk_memory>(ctx.gpu, ctx.device, ledger_);
    // Pace's own device has what GPU work needs (create_device); an application's says so.
    ctx.gpu_work = !app_.device || app_.gpu_work;
    if (ctx.gpu_work)
        ctx.push_descriptors =
            reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(vkGetDeviceProcAddr(ctx.device, "vkCmdPushDescriptorSetKHR"));
    frames.pass_recorder.reset(new vk_recorder{*this});
    const VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO, nullptr,
                                       VK_COMMAND_POOL_CREATE_TRANSIENT_BIT, ctx.queue_family};
    PACE_VK_TRY(vkCreateCommandPool(ctx.device, &pool, nullptr, &ctx.upload_pool));
    const VkPipelineCacheCreateInfo cache{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
    PACE_VK_TRY(vkCreatePipelineCache(ctx.device, &cache, nullptr, &pipes.cache));
    if (status s = create_layouts(); !s) return s;
    if (status s = create_samplers(); !s) return s;

    auto ring = make_buffer("pace.pass_constants", vk_layouts::pass_slot_size * frames_in_flight, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                            VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    if (!ring) return ring.err();
    layouts.pass_ring = *ring;
    const VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO, nullptr, layouts.descriptor_pool, 1,
                                            &layouts.pass_layout};
    PACE_VK_TRY(vkAllocateDescriptorSets(ctx.device, &alloc, &layouts.pass_set));
    const VkDescriptorBufferInfo pass_info{layouts.pass_ring.buffer, 0, sizeof(pass_constants)};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = layouts.pass_set;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC;
    write.pBufferInfo = &pass_info;
    vkUpdateDescriptorSets(ctx.device, 1, &write, 0, nullptr);
    ++stats.vk.descriptor_writes;

    for (vk_frame& f : frames.slots) {
        const VkCommandPoolCreateInfo fp{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO, nullptr, 0, ctx.queue_family};
        PACE_VK_TRY(vkCreateCommandPool(ctx.device, &fp, nullptr, &f.pool));
        const VkCommandBufferAllocateInfo cb{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO, nullptr, f.pool,
                                             VK_COMMAND_BUFFER_LEVEL_PRIMARY, 1};
        PACE_VK_TRY(vkAllocateCommandBuffers(ctx.device, &cb, &f.cmd));
        for (vk_worker& w : f.workers) PACE_VK_TRY(vkCreateCommandPool(ctx.device, &fp, nullptr, &w.pool));
        const VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        PACE_VK_TRY(vkCreateFence(ctx.device, &fence, nullptr, &f.fence));
        if (ctx.timestamps) {
            const VkQueryPoolCreateInfo q{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO, nullptr, 0, VK_QUERY_TYPE_TIMESTAMP,
                                          max_timestamps, 0};
            PACE_VK_TRY(vkCreateQueryPool(ctx.device, &q, nullptr, &f.queries));
        }
    }

    const std::uint8_t white[4] = {255, 255, 255, 255};
    auto blank = create_texture({.name = "pace.blank", .width = 1, .height = 1, .pixels = std::as_bytes(std::span(white))});
    if (!blank) return blank.err();
    pools.blank_texture = *blank;

    if (window_) {
        if (status st = window_->create_swapchain(ctx.gpu, ctx.device); !st) return st;
        const VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        for (VkSemaphore& sem : frames.acquired) PACE_VK_TRY(vkCreateSemaphore(ctx.device, &si, nullptr, &sem));
    }

    render_target_desc d{.name = "pace.default_target", .width = options_.width, .height = options_.height};
    auto t = make_target(d);  // owned directly; its textures are in the texture pool
    if (!t) return t.err();
    pools.default_target = std::move(*t);
    return {};
}

void vk_frames::recorder_deleter::operator()(vk_recorder* r) const { delete r; }

vk_device::~vk_device() {
    const bool own_instance = !app_.instance, own_device = !app_.device;
    if (!ctx.device) {
        if (ctx.instance && own_instance) vkDestroyInstance(ctx.instance, nullptr);
        return;
    }
    (void)vkDeviceWaitIdle(ctx.device);  // result ignored: a lost device is destroyed all the same
    if (window_) window_->destroy(ctx.instance, ctx.device);
    for (VkSemaphore sem : frames.acquired)
        if (sem) vkDestroySemaphore(ctx.device, sem, nullptr);
    for (vk_frame& f : frames.slots) {
        vkDestroyCommandPool(ctx.device, f.pool, nullptr);
        for (vk_worker& w : f.workers) vkDestroyCommandPool(ctx.device, w.pool, nullptr);
        vkDestroyFence(ctx.device, f.fence, nullptr);
        if (f.queries) vkDestroyQueryPool(ctx.device, f.queries, nullptr);
        free_buffer(f.staging);
        for (vk_buffer& r : f.retired_staging) free_buffer(r);
    }
    free_buffer(pools.readback);
    for (vk_pipeline_object& p : pipes.objects) {
        for (auto& [k, v] : p.variants) vkDestroyPipeline(ctx.device, v, nullptr);
        if (p.compute) vkDestroyPipeline(ctx.device, p.compute, nullptr);
    }
    for (auto& [k, m] : pipes.modules) vkDestroyShaderModule(ctx.device, m, nullptr);
    for (auto& [k, s] : pools.samplers) vkDestroySampler(ctx.device, s, nullptr);
    pools.parameters.for_each([&](parameter_block_handle, vk_parameters& p) {
        vkDestroyBuffer(ctx.device, p.ubo, nullptr);
        ctx.memory->free(p.memory);
    });
    // Targets' colour and depth images are in the texture pool.
    pools.textures.for_each([&](texture_handle, vk_image& img) { free_image(img); });
    pools.buffers.for_each([&](buffer_handle, vk_buffer& b) { free_buffer(b); });
    free_buffer(layouts.pass_ring);
    vkDestroyDescriptorPool(ctx.device, layouts.descriptor_pool, nullptr);
    vkDestroyPipelineLayout(ctx.device, layouts.pipeline_layout, nullptr);
    vkDestroyDescriptorSetLayout(ctx.device, layouts.pass_layout, nullptr);
    vkDestroyDescriptorSetLayout(ctx.device, layouts.material_layout, nullptr);
    vkDestroyDescriptorSetLayout(ctx.device, layouts.storage_layout, nullptr);
    vkDestroyPipelineCache(ctx.device, pipes.cache, nullptr);
    vkDestroyCommandPool(ctx.device, ctx.upload_pool, nullptr);
    ctx.memory.reset();
    if (own_device) vkDestroyDevice(ctx.device, nullptr);
    if (!own_instance) return;  // the application's instance and device stay as they were
    if (ctx.messenger) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(ctx.instance, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(ctx.instance, ctx.messenger, nullptr);
    }
    vkDestroyInstance(ctx.instance, nullptr);
}

status vk_device::submit_now(const std::function<void(VkCommandBuffer)>& record) {
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    const VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO, nullptr, ctx.upload_pool,
                                            VK_COMMAND_BUFFER_LEVEL_PRIMARY, 1};
    PACE_VK_TRY(vkAllocateCommandBuffers(ctx.device, &alloc, &cmd));
    const VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO, nullptr,
                                         VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT, nullptr};
    PACE_VK_TRY(vkBeginCommandBuffer(cmd, &begin));
    ++stats.vk.command_buffers;
    record(cmd);
    PACE_VK_TRY(vkEndCommandBuffer(cmd));
    const VkCommandBufferSubmitInfo cb{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO, nullptr, cmd, 0};
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cb;
    VkFence fence = VK_NULL_HANDLE;
    const VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    PACE_VK_TRY(vkCreateFence(ctx.device, &fi, nullptr, &fence));
    ++stats.vk.submissions;
    VkResult r = vkQueueSubmit2(ctx.queue, 1, &submit, fence);
    if (r == VK_SUCCESS) r = vkWaitForFences(ctx.device, 1, &fence, VK_TRUE, UINT64_MAX);
    vkDestroyFence(ctx.device, fence, nullptr);
    vkFreeCommandBuffers(ctx.device, ctx.upload_pool, 1, &cmd);
    if (r != VK_SUCCESS) return make_error(log_code::backend_message, "vk: one-time submit failed: " + result_name(r));
    return {};
}

status vk_device::finish() {
    if (VkResult r = vkQueueWaitIdle(ctx.queue); r != VK_SUCCESS)
        return make_error(log_code::backend_message, "vk: vkQueueWaitIdle: " + result_name(r));
    return {};
}

status vk_device::read_pixels_into(render_target_handle target, image_rgba8& into) {
    vk_target* t = target_of(target);
    if (!t) return make_error(pools.targets.state(target) == handle_state::stale ? log_code::stale_handle : log_code::invalid_handle,
                              "read_pixels: render target handle is not live");
    if (!t->color.valid()) return make_error(log_code::invalid_argument, "read_pixels: the target is depth-only");
    vk_image* color = pools.textures.get(t->color);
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
    if (pools.readback.buffer && pools.readback.size >= bytes) return &pools.readback;
    free_buffer(pools.readback);
    auto made = make_buffer("pace.readback", bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                            VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    if (!made) return made.err();
    pools.readback = std::move(*made);
    return &pools.readback;
}

result<std::vector<std::byte>> vk_device::read_buffer(buffer_handle h, std::uint64_t offset, std::uint64_t size) {
    vk_buffer* b = pools.buffers.get(h);
    if (!b) return not_live(pools.buffers.state(h), "read_buffer", "buffer", h);
    auto range = read_range(b->name, b->size, offset, size);
    if (!range) return range.err();
    std::vector<std::byte> out(*range);
    if (status s = read_buffer_into(h, offset, out); !s) return s.err();
    return out;
}

status vk_device::read_buffer_into(buffer_handle h, std::uint64_t offset, std::span<std::byte> into) {
    vk_buffer* b = pools.buffers.get(h);
    if (!b) return not_live(pools.buffers.state(h), "read_buffer", "buffer", h);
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
    backend_counters c = stats.backend;
    c.warnings = stats.warnings;
    return c;
}

std::vector<named_count> vk_device::details() const {
    return {{"command_buffers", stats.vk.command_buffers},
            {"submissions", stats.vk.submissions},
            {"pipeline_binds", stats.vk.pipeline_binds},
            {"descriptor_binds", stats.vk.descriptor_binds},
            {"descriptor_writes", stats.vk.descriptor_writes},
            {"dispatches", stats.vk.dispatches},
            {"indirect_draw_commands", stats.vk.indirect_draws}};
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

extent2d vk_device::default_target_size() const { return {pools.default_target.width, pools.default_target.height}; }
std::vector<gpu_pass_time> vk_device::gpu_times() { return frames.latest_times; }

}  // namespace pace::vk
