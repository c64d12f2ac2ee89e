#include "vk/context.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "vk/check.h"

namespace vk {
namespace {

constexpr const char* VALIDATION_LAYER = "VK_LAYER_KHRONOS_validation";
constexpr const char* NO_DEVICE_HINT =
    "install a Vulkan 1.3 driver (for the CPU driver lavapipe: apt-get install mesa-vulkan-drivers)";

bool has_layer(const char* name) {
    uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    return std::any_of(layers.begin(), layers.end(), [&](const VkLayerProperties& layer) {
        return std::strcmp(layer.layerName, name) == 0;
    });
}

bool has_device_extension(VkPhysicalDevice device, const char* name) {
    uint32_t count = 0;
    vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr);
    std::vector<VkExtensionProperties> extensions(count);
    vkEnumerateDeviceExtensionProperties(device, nullptr, &count, extensions.data());
    return std::any_of(extensions.begin(), extensions.end(), [&](const VkExtensionProperties& extension) {
        return std::strcmp(extension.extensionName, name) == 0;
    });
}

// Preference when --device is not given: discrete > integrated > virtual > CPU.
int type_rank(VkPhysicalDeviceType type) {
    switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
        return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
        return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
        return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
        return 1;
    default:
        return 0;
    }
}

const char* type_name(VkPhysicalDeviceType type) {
    switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
        return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
        return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
        return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
        return "CPU";
    default:
        return "other";
    }
}

std::string lowercase(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
    return text;
}

struct Candidate {
    VkPhysicalDevice device = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties{};
    uint32_t queue_family = 0;
    std::string unusable_reason; // empty when usable
};

Candidate inspect(VkPhysicalDevice device, VkSurfaceKHR surface, bool need_swapchain) {
    Candidate candidate;
    candidate.device = device;
    vkGetPhysicalDeviceProperties(device, &candidate.properties);
    if (candidate.properties.apiVersion < VK_API_VERSION_1_3) {
        candidate.unusable_reason =
            "supports only Vulkan " + std::to_string(VK_API_VERSION_MAJOR(candidate.properties.apiVersion)) +
            "." + std::to_string(VK_API_VERSION_MINOR(candidate.properties.apiVersion));
        return candidate;
    }
    VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &features13};
    vkGetPhysicalDeviceFeatures2(device, &features);
    if (!features13.dynamicRendering || !features13.synchronization2) {
        candidate.unusable_reason = "lacks dynamic rendering or synchronization2";
        return candidate;
    }
    if (need_swapchain && !has_device_extension(device, VK_KHR_SWAPCHAIN_EXTENSION_NAME)) {
        candidate.unusable_reason = "has no VK_KHR_swapchain";
        return candidate;
    }
    uint32_t family_count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(device, &family_count, nullptr);
    std::vector<VkQueueFamilyProperties> families(family_count);
    vkGetPhysicalDeviceQueueFamilyProperties(device, &family_count, families.data());
    for (uint32_t i = 0; i < family_count; ++i) {
        if (!(families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT))
            continue;
        VkBool32 can_present = VK_TRUE;
        if (surface != VK_NULL_HANDLE)
            vkGetPhysicalDeviceSurfaceSupportKHR(device, i, surface, &can_present);
        if (can_present) {
            candidate.queue_family = i;
            return candidate;
        }
    }
    candidate.unusable_reason =
        surface ? "has no graphics queue that can present to the window" : "has no graphics queue";
    return candidate;
}

} // namespace

Context::Context(const ContextOptions& options) : memory_budget_(options.memory_budget) {
    create_instance(options);
    if (options.create_surface) {
        surface = options.create_surface(instance);
        if (surface == VK_NULL_HANDLE)
            throw VulkanError("could not create a Vulkan surface for the window",
                              VK_ERROR_INITIALIZATION_FAILED);
    }
    choose_physical_device(options);
    create_device(options);
}

Context::~Context() {
    if (device) {
        vkDeviceWaitIdle(device);
        vkDestroyCommandPool(device, one_shot_pool_, nullptr);
        vkDestroyDevice(device, nullptr);
    }
    if (surface)
        vkDestroySurfaceKHR(instance, surface, nullptr);
    if (messenger_) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
        destroy(instance, messenger_, nullptr);
    }
    if (instance)
        vkDestroyInstance(instance, nullptr);
}

VKAPI_ATTR VkBool32 VKAPI_CALL Context::on_debug_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                         VkDebugUtilsMessageTypeFlagsEXT types,
                                                         const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                         void* user) {
    auto* counter = static_cast<std::atomic<uint32_t>*>(user);
    bool is_error = severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    bool counts = (types & (VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                            VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT)) != 0;
    if (counts && counter)
        ++*counter;
    std::fprintf(stderr, "validation %s: %s\n", is_error ? "error" : "warning", data->pMessage);
    return VK_FALSE;
}

void Context::create_instance(const ContextOptions& options) {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "vkphong";
    app.pEngineName = "vkphong";
    app.apiVersion = VK_API_VERSION_1_3;

    std::vector<const char*> extensions = options.instance_extensions;
    std::vector<const char*> layers;
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    const VkValidationFeatureEnableEXT enabled_features[] = {
        VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    VkDebugUtilsMessengerCreateInfoEXT messenger_info{
        VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messenger_info.messageSeverity =
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messenger_info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                                 VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                                 VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messenger_info.pfnUserCallback = on_debug_message;
    messenger_info.pUserData = options.validation_messages;

    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    if (options.validation) {
        if (!has_layer(VALIDATION_LAYER))
            throw VulkanError(
                "--validation needs the Khronos validation layer: apt-get install vulkan-validationlayers",
                VK_ERROR_LAYER_NOT_PRESENT);
        layers.push_back(VALIDATION_LAYER);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
        extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
        features.enabledValidationFeatureCount = 1;
        features.pEnabledValidationFeatures = enabled_features;
        // Chained so that messages from instance creation itself are reported as well.
        features.pNext = &messenger_info;
        info.pNext = &features;
    }
    info.enabledLayerCount = static_cast<uint32_t>(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();

    VkResult result = vkCreateInstance(&info, nullptr, &instance);
    if (result == VK_ERROR_INCOMPATIBLE_DRIVER || result == VK_ERROR_INITIALIZATION_FAILED)
        throw VulkanError(
            std::string("no usable Vulkan driver (") + result_name(result) + "): " + NO_DEVICE_HINT, result);
    if (result == VK_ERROR_EXTENSION_NOT_PRESENT)
        throw VulkanError("the Vulkan driver lacks a required instance extension (window-system support?)",
                          result);
    VK_CHECK(result);

    if (options.validation) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
        VK_CHECK(create(instance, &messenger_info, nullptr, &messenger_));
    }
}

void Context::choose_physical_device(const ContextOptions& options) {
    uint32_t count = 0;
    VkResult result = vkEnumeratePhysicalDevices(instance, &count, nullptr);
    if (result == VK_ERROR_INITIALIZATION_FAILED || count == 0)
        throw VulkanError(std::string("no Vulkan device found: ") + NO_DEVICE_HINT,
                          VK_ERROR_INITIALIZATION_FAILED);
    VK_CHECK(result);
    std::vector<VkPhysicalDevice> devices(count);
    VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, devices.data()));

    std::vector<Candidate> candidates;
    for (VkPhysicalDevice device : devices)
        candidates.push_back(inspect(device, surface, options.need_swapchain));

    std::string listing;
    for (size_t i = 0; i < candidates.size(); ++i) {
        const Candidate& c = candidates[i];
        listing += "  [" + std::to_string(i) + "] " + c.properties.deviceName + " (" +
                   type_name(c.properties.deviceType) + ")" +
                   (c.unusable_reason.empty() ? "" : ": unusable, " + c.unusable_reason) + "\n";
    }

    const Candidate* chosen = nullptr;
    std::string why;
    const std::string& selector = options.device_selector;
    if (!selector.empty()) {
        bool is_index =
            std::all_of(selector.begin(), selector.end(), [](unsigned char c) { return std::isdigit(c); });
        for (size_t i = 0; i < candidates.size() && !chosen; ++i) {
            bool matches = is_index
                               ? std::to_string(i) == selector
                               : lowercase(candidates[i].properties.deviceName).find(lowercase(selector)) !=
                                     std::string::npos;
            if (matches && candidates[i].unusable_reason.empty())
                chosen = &candidates[i];
        }
        if (!chosen)
            throw VulkanError("--device " + selector + ": no usable device matches; devices:\n" + listing,
                              VK_ERROR_INITIALIZATION_FAILED);
        why = "selected by --device " + selector;
    } else {
        for (const Candidate& c : candidates) {
            if (c.unusable_reason.empty() &&
                (!chosen || type_rank(c.properties.deviceType) > type_rank(chosen->properties.deviceType)))
                chosen = &c;
        }
        if (!chosen)
            throw VulkanError(std::string("no usable Vulkan 1.3 device; ") + NO_DEVICE_HINT + "; devices:\n" +
                                  listing,
                              VK_ERROR_INITIALIZATION_FAILED);
        why = std::string("preferred type ") + type_name(chosen->properties.deviceType) +
              " (discrete > integrated > virtual > CPU)";
    }
    physical_device = chosen->device;
    properties = chosen->properties;
    queue_family = chosen->queue_family;
    vkGetPhysicalDeviceMemoryProperties(physical_device, &memory_properties);

    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 properties2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
    vkGetPhysicalDeviceProperties2(physical_device, &properties2);
    driver_info = std::string(driver.driverName) + " " + driver.driverInfo;

    if (options.verbose)
        std::cerr << "Vulkan devices:\n"
                  << listing << "using " << properties.deviceName << " (" << driver_info << "): " << why
                  << "\n";
}

void Context::create_device(const ContextOptions& options) {
    float priority = 1.0f;
    VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queue_info.queueFamilyIndex = queue_family;
    queue_info.queueCount = 1;
    queue_info.pQueuePriorities = &priority;

    VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    features13.dynamicRendering = VK_TRUE;
    features13.synchronization2 = VK_TRUE;
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &features13};
    VkPhysicalDeviceFeatures supported{};
    vkGetPhysicalDeviceFeatures(physical_device, &supported);
    features.features.samplerAnisotropy = supported.samplerAnisotropy;
    features.features.pipelineStatisticsQuery = supported.pipelineStatisticsQuery;
    pipeline_statistics = supported.pipelineStatisticsQuery == VK_TRUE;

    std::vector<const char*> extensions;
    if (options.need_swapchain)
        extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);

    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features};
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queue_info;
    info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    VK_CHECK(vkCreateDevice(physical_device, &info, nullptr, &device));
    vkGetDeviceQueue(device, queue_family, 0, &queue);

    VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool_info.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
    pool_info.queueFamilyIndex = queue_family;
    VK_CHECK(vkCreateCommandPool(device, &pool_info, nullptr, &one_shot_pool_));
}

void Context::submit_once(const std::function<void(VkCommandBuffer)>& record) const {
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = one_shot_pool_;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VK_CHECK(vkAllocateCommandBuffers(device, &alloc, &cmd));

    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VkFence fence = VK_NULL_HANDLE;
    VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkResult result = vkBeginCommandBuffer(cmd, &begin);
    if (result == VK_SUCCESS) {
        record(cmd);
        result = vkEndCommandBuffer(cmd);
    }
    if (result == VK_SUCCESS)
        result = vkCreateFence(device, &fence_info, nullptr, &fence);
    if (result == VK_SUCCESS) {
        VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
        cmd_info.commandBuffer = cmd;
        VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
        submit.commandBufferInfoCount = 1;
        submit.pCommandBufferInfos = &cmd_info;
        result = vkQueueSubmit2(queue, 1, &submit, fence);
    }
    if (result == VK_SUCCESS)
        result = vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX);
    vkDestroyFence(device, fence, nullptr);
    vkFreeCommandBuffers(device, one_shot_pool_, 1, &cmd);
    VK_CHECK(result);
}

uint32_t Context::find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags flags) const {
    for (uint32_t i = 0; i < memory_properties.memoryTypeCount; ++i) {
        if ((type_bits & (1u << i)) && (memory_properties.memoryTypes[i].propertyFlags & flags) == flags)
            return i;
    }
    throw VulkanError("no Vulkan memory type with the required properties", VK_ERROR_OUT_OF_DEVICE_MEMORY);
}

VkDeviceMemory Context::allocate_memory(const VkMemoryRequirements& requirements,
                                        VkMemoryPropertyFlags flags) const {
    if (memory_budget_ && memory_in_use_ + requirements.size > memory_budget_)
        throw VulkanError("out of device memory: " + std::to_string(requirements.size) +
                              " more bytes would exceed the " + "memory budget of " +
                              std::to_string(memory_budget_ >> 20) + " MiB",
                          VK_ERROR_OUT_OF_DEVICE_MEMORY);
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = requirements.size;
    info.memoryTypeIndex = find_memory_type(requirements.memoryTypeBits, flags);
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VK_CHECK(vkAllocateMemory(device, &info, nullptr, &memory));
    memory_in_use_ += requirements.size;
    return memory;
}

void Context::free_memory(VkDeviceMemory memory, VkDeviceSize size) const {
    if (memory == VK_NULL_HANDLE)
        return;
    vkFreeMemory(device, memory, nullptr); // unmaps implicitly
    memory_in_use_ -= size;
}

} // namespace vk
