// The instance (with validation and synchronization validation when asked for), the debug
// messenger that counts every message, and the choice of physical device.
#include <cstdlib>
#include <cstring>

#include "vk_device.hpp"

namespace pace::vk {

std::string result_name(VkResult r) {
    switch (r) {
#define PACE_VK_RESULT(name) \
    case name: return #name;
        PACE_VK_RESULT(VK_SUCCESS)
        PACE_VK_RESULT(VK_NOT_READY)
        PACE_VK_RESULT(VK_TIMEOUT)
        PACE_VK_RESULT(VK_INCOMPLETE)
        PACE_VK_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
        PACE_VK_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        PACE_VK_RESULT(VK_ERROR_INITIALIZATION_FAILED)
        PACE_VK_RESULT(VK_ERROR_DEVICE_LOST)
        PACE_VK_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
        PACE_VK_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
        PACE_VK_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
        PACE_VK_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
        PACE_VK_RESULT(VK_ERROR_SURFACE_LOST_KHR)
        PACE_VK_RESULT(VK_ERROR_OUT_OF_DATE_KHR)
        PACE_VK_RESULT(VK_SUBOPTIMAL_KHR)
#undef PACE_VK_RESULT
        default: return "VkResult " + std::to_string(int(r));
    }
}

status vk_check(VkResult r, std::string_view call) {
    if (r == VK_SUCCESS) return {};
    const std::string_view name = call.substr(0, call.find('('));
    const log_code code = r == VK_ERROR_OUT_OF_DEVICE_MEMORY || r == VK_ERROR_OUT_OF_HOST_MEMORY ? log_code::device_creation_failed
                                                                                               : log_code::backend_message;
    return make_error(code, "vk: " + std::string(name) + ": " + result_name(r));
}

namespace {

VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                          VkDebugUtilsMessageTypeFlagsEXT type, const VkDebugUtilsMessengerCallbackDataEXT* data,
                                          void* user) {
    // The loader's own notes (e.g. that VK_INSTANCE_LAYERS added a layer) are general messages,
    // not findings about Pace's use of the API: they go to the log at debug level, uncounted.
    const bool loader_note = type == VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT && data && data->pMessageIdName &&
                             std::strcmp(data->pMessageIdName, "Loader Message") == 0 &&
                             severity < VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    if (loader_note) {
        log(log_level::debug, log_code::backend_message, std::string("vk loader: ") + data->pMessage);
        return VK_FALSE;
    }
    if (severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT)
        static_cast<vk_device*>(user)->on_validation_message(severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT,
                                                             type == VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT ? "vk loader: "
                                                                                                                 : "vk validation: ",
                                                             data && data->pMessage ? data->pMessage : "");
    return VK_FALSE;
}

bool has_layer(const char* name) {
    std::uint32_t n = 0;
    if (vkEnumerateInstanceLayerProperties(&n, nullptr) != VK_SUCCESS) return false;  // none listed: none there
    std::vector<VkLayerProperties> layers(n);
    if (vkEnumerateInstanceLayerProperties(&n, layers.data()) < VK_SUCCESS) return false;
    layers.resize(n);
    for (const VkLayerProperties& l : layers)
        if (std::strcmp(l.layerName, name) == 0) return true;
    return false;
}

bool has_instance_extension(const char* name) {
    std::uint32_t n = 0;
    if (vkEnumerateInstanceExtensionProperties(nullptr, &n, nullptr) != VK_SUCCESS) return false;
    std::vector<VkExtensionProperties> exts(n);
    if (vkEnumerateInstanceExtensionProperties(nullptr, &n, exts.data()) < VK_SUCCESS) return false;
    exts.resize(n);
    for (const VkExtensionProperties& e : exts)
        if (std::strcmp(e.extensionName, name) == 0) return true;
    return false;
}

int device_rank(VkPhysicalDeviceType t) {
    switch (t) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
        default: return 4;
    }
}

}  // namespace

void vk_device::on_validation_message(bool is_error, const char* prefix, const char* message) {
    if (is_error) {
        ++stats.backend.errors;
        log(log_level::error, log_code::backend_message, std::string(prefix) + message);
    } else {
        ++stats.warnings;
        log(log_level::warning, log_code::backend_message, std::string(prefix) + message);
    }
}

status vk_device::create_instance() {
    const VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO, nullptr, "pace", 1, "pace", 1, VK_API_VERSION_1_3};
    std::vector<const char*> layers, extensions;
    const bool debug_utils = has_instance_extension(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    if (debug_utils) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    if (window_)
        for (const char* e : vk_window::instance_extensions()) extensions.push_back(e);
    if (options_.validation) {
        if (!has_layer("VK_LAYER_KHRONOS_validation"))
            return make_error(log_code::device_creation_failed,
                              "vk: validation asked for but VK_LAYER_KHRONOS_validation is not installed "
                              "(Debian package vulkan-validationlayers)");
        layers.push_back("VK_LAYER_KHRONOS_validation");
    }
    const VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    const VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT, nullptr, 1, enables, 0, nullptr};
    VkDebugUtilsMessengerCreateInfoEXT messenger{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messenger.pNext = options_.validation ? &features : nullptr;
    messenger.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messenger.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                            VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messenger.pfnUserCallback = on_message;
    messenger.pUserData = this;

    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pNext = debug_utils ? static_cast<const void*>(&messenger) : (options_.validation ? &features : nullptr);
    info.pApplicationInfo = &app;
    info.enabledLayerCount = std::uint32_t(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = std::uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    if (VkResult r = vkCreateInstance(&info, nullptr, &ctx.instance); r != VK_SUCCESS) {
        if (r == VK_ERROR_INCOMPATIBLE_DRIVER)
            return make_error(log_code::device_creation_failed,
                              "vk: no Vulkan 1.3 driver found (on Debian, lavapipe is in mesa-vulkan-drivers)");
        return make_error(log_code::device_creation_failed, "vk: vkCreateInstance failed: " + result_name(r));
    }
    if (debug_utils) {
        messenger.pNext = nullptr;  // the validation features belong to the instance only
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(ctx.instance, "vkCreateDebugUtilsMessengerEXT"));
        if (create) create(ctx.instance, &messenger, nullptr, &ctx.messenger);
        ctx.set_object_name = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
            vkGetInstanceProcAddr(ctx.instance, "vkSetDebugUtilsObjectNameEXT"));
        ctx.begin_label = reinterpret_cast<PFN_vkCmdBeginDebugUtilsLabelEXT>(
            vkGetInstanceProcAddr(ctx.instance, "vkCmdBeginDebugUtilsLabelEXT"));
        ctx.end_label = reinterpret_cast<PFN_vkCmdEndDebugUtilsLabelEXT>(
            vkGetInstanceProcAddr(ctx.instance, "vkCmdEndDebugUtilsLabelEXT"));
    }
    return {};
}

std::vector<std::string> list_devices(VkInstance instance) {
    std::uint32_t n = 0;
    if (VkResult r = vkEnumeratePhysicalDevices(instance, &n, nullptr); r != VK_SUCCESS) return {"no devices: " + result_name(r)};
    std::vector<VkPhysicalDevice> gpus(n);
    if (VkResult r = vkEnumeratePhysicalDevices(instance, &n, gpus.data()); r < VK_SUCCESS) return {"no devices: " + result_name(r)};
    std::vector<std::string> out;
    for (std::uint32_t i = 0; i < n; ++i) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(gpus[i], &p);
        out.push_back(std::to_string(i) + ": " + p.deviceName + " (Vulkan " + std::to_string(VK_API_VERSION_MAJOR(p.apiVersion)) +
                      "." + std::to_string(VK_API_VERSION_MINOR(p.apiVersion)) + ")");
    }
    return out;
}

status vk_device::choose_device() {
    std::uint32_t n = 0;
    PACE_VK_TRY(vkEnumeratePhysicalDevices(ctx.instance, &n, nullptr));
    std::vector<VkPhysicalDevice> gpus(n);
    if (VkResult r = vkEnumeratePhysicalDevices(ctx.instance, &n, gpus.data()); r < VK_SUCCESS)
        return vk_check(r, "vkEnumeratePhysicalDevices");
    if (n == 0)
        return make_error(log_code::device_creation_failed,
                          "vk: no Vulkan device found (on Debian, lavapipe is in mesa-vulkan-drivers)");
    std::string listing;
    for (const std::string& line : list_devices(ctx.instance)) listing += "\n  " + line;
    int best = -1, best_rank = 99;
    for (std::uint32_t i = 0; i < n; ++i) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(gpus[i], &p);
        if (!options_.device.empty()) {
            char* end = nullptr;
            const long index = std::strtol(options_.device.c_str(), &end, 10);
            const bool by_index = end && *end == '\0';
            if ((by_index && index == long(i)) || (!by_index && std::strstr(p.deviceName, options_.device.c_str())))
                best = int(i);
            continue;
        }
        if (p.apiVersion < VK_API_VERSION_1_3) continue;
        if (device_rank(p.deviceType) < best_rank) best = int(i), best_rank = device_rank(p.deviceType);
    }
    if (best < 0)  // the machine lacks it: a run-time failure, not a bad command line
        return make_error(log_code::device_creation_failed,
                          options_.device.empty() ? "vk: no device supports Vulkan 1.3; devices:" + listing
                                                  : "vk: no device '" + options_.device + "'; devices:" + listing);
    ctx.gpu = gpus[std::size_t(best)];
    vkGetPhysicalDeviceProperties(ctx.gpu, &ctx.gpu_props);
    if (ctx.gpu_props.apiVersion < VK_API_VERSION_1_3)
        return make_error(log_code::device_creation_failed,
                          std::string("vk: ") + ctx.gpu_props.deviceName + " does not support Vulkan 1.3");
    return {};
}

}  // namespace pace::vk
