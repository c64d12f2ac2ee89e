#include "vk/context.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "vk/check.h"
#include "vk/device_choice.h"

namespace vk {
namespace {

constexpr const char* VALIDATION_LAYER = "VK_LAYER_KHRONOS_validation";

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

// What choose_device needs to know about a device. The Vulkan 1.3 features are asked only of a
// 1.3 device (an older one does not know their structure); presentation only with a surface.
DeviceDescription describe(VkPhysicalDevice device, VkSurfaceKHR surface) {
    VkPhysicalDeviceProperties properties{};
    vkGetPhysicalDeviceProperties(device, &properties);
    DeviceDescription description;
    description.name = properties.deviceName;
    description.type = properties.deviceType;
    description.api_version = properties.apiVersion;
    if (properties.apiVersion >= VK_API_VERSION_1_3) {
        VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
        VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &features13};
        vkGetPhysicalDeviceFeatures2(device, &features);
        description.dynamic_rendering = features13.dynamicRendering;
        description.synchronization2 = features13.synchronization2;
    }
    description.swapchain = has_device_extension(device, VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    uint32_t family_count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(device, &family_count, nullptr);
    std::vector<VkQueueFamilyProperties> families(family_count);
    vkGetPhysicalDeviceQueueFamilyProperties(device, &family_count, families.data());
    for (uint32_t i = 0; i < family_count; ++i) {
        VkBool32 can_present = VK_FALSE;
        if (surface != VK_NULL_HANDLE)
            vkGetPhysicalDeviceSurfaceSupportKHR(device, i, surface, &can_present);
        description.queue_families.push_back(
            {(families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) != 0, can_present == VK_TRUE});
    }
    return description;
}

} // namespace

Context::Context(const ContextOptions& options) : memory_budget_(options.memory_budget) {
    create_instance(options);
    if (options.create_surface) {
        VkSurfaceKHR surface = inject_failure() ? VK_NULL_HANDLE : options.create_surface(instance());
        if (surface == VK_NULL_HANDLE)
            throw VulkanError("could not create a Vulkan surface for the window",
                              VK_ERROR_INITIALIZATION_FAILED);
        surface_.instance = instance();
        surface_.destroy = vkDestroySurfaceKHR;
        surface_.handle = surface;
    }
    choose_physical_device(options);
    create_device(options);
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

    VkInstance instance = VK_NULL_HANDLE;
    VkResult result = VK_CALL(vkCreateInstance(&info, nullptr, &instance));
    if (result == VK_ERROR_INCOMPATIBLE_DRIVER || result == VK_ERROR_INITIALIZATION_FAILED)
        throw VulkanError(
            std::string("no usable Vulkan driver (") + result_name(result) + "): " + NO_DEVICE_HINT, result);
    if (result == VK_ERROR_EXTENSION_NOT_PRESENT)
        throw VulkanError("the Vulkan driver lacks a required instance extension (window-system support?)",
                          result);
    VK_CHECK_RESULT(result, "vkCreateInstance");
    instance_.reset(instance);

    if (options.validation) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
        VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
        VK_CHECK(create(instance, &messenger_info, nullptr, &messenger));
        messenger_.instance = instance;
        messenger_.destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
        messenger_.handle = messenger;
    }
}

void Context::choose_physical_device(const ContextOptions& options) {
    uint32_t count = 0;
    VkResult result = VK_CALL(vkEnumeratePhysicalDevices(instance(), &count, nullptr));
    if (result == VK_ERROR_INITIALIZATION_FAILED || count == 0)
        throw VulkanError(std::string("no Vulkan device found: ") + NO_DEVICE_HINT,
                          VK_ERROR_INITIALIZATION_FAILED);
    VK_CHECK_RESULT(result, "vkEnumeratePhysicalDevices");
    std::vector<VkPhysicalDevice> devices(count);
    VK_CHECK(vkEnumeratePhysicalDevices(instance(), &count, devices.data()));

    std::vector<DeviceDescription> descriptions;
    for (VkPhysicalDevice device : devices)
        descriptions.push_back(describe(device, surface()));
    DeviceChoice choice = choose_device(descriptions, {options.need_swapchain, surface() != VK_NULL_HANDLE},
                                        options.device_selector);
    if (!choice.error.empty())
        throw VulkanError(choice.error, VK_ERROR_INITIALIZATION_FAILED);
    physical_device_ = devices[choice.index];
    vkGetPhysicalDeviceProperties(physical_device_, &properties);
    queue_family_ = choice.queue_family;
    vkGetPhysicalDeviceMemoryProperties(physical_device_, &memory_properties);
    depth_formats = choose_depth_formats([this](VkFormat format) {
        VkFormatProperties3 features{VK_STRUCTURE_TYPE_FORMAT_PROPERTIES_3};
        VkFormatProperties2 format_properties{VK_STRUCTURE_TYPE_FORMAT_PROPERTIES_2, &features};
        vkGetPhysicalDeviceFormatProperties2(physical_device_, format, &format_properties);
        return features.optimalTilingFeatures;
    });

    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 properties2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
    vkGetPhysicalDeviceProperties2(physical_device_, &properties2);
    driver_info = std::string(driver.driverName) + " " + driver.driverInfo;

    device_report = "Vulkan devices:\n" + choice.listing + "using " + properties.deviceName + " (" + driver_info +
                    "): " + choice.why + "\n";
    if (options.verbose)
        std::cerr << device_report;
}

void Context::create_device(const ContextOptions& options) {
    float priority = 1.0f;
    VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queue_info.queueFamilyIndex = queue_family_;
    queue_info.queueCount = 1;
    queue_info.pQueuePriorities = &priority;

    VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    features13.dynamicRendering = VK_TRUE;
    features13.synchronization2 = VK_TRUE;
    // Every Vulkan 1.3 device has it; glslang's SPIR-V 1.6 compute shaders need it (LocalSizeId).
    features13.maintenance4 = VK_TRUE;
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &features13};
    VkPhysicalDeviceFeatures supported{};
    vkGetPhysicalDeviceFeatures(physical_device_, &supported);
    features.features.samplerAnisotropy = supported.samplerAnisotropy;
    features.features.imageCubeArray = supported.imageCubeArray; // the point lights' shadow maps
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
    VkDevice device = VK_NULL_HANDLE;
    VK_CHECK(vkCreateDevice(physical_device_, &info, nullptr, &device));
    device_.reset(device);
    vkGetDeviceQueue(device, queue_family_, 0, &queue_);
    one_shot_pool_ = create_command_pool(device, queue_family_, VK_COMMAND_POOL_CREATE_TRANSIENT_BIT);
}

void Context::submit_once(const std::function<void(VkCommandBuffer)>& record) const {
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = one_shot_pool_.get();
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkDevice device = this->device();
    VK_CHECK(vkAllocateCommandBuffers(device, &alloc, &cmd));

    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VkFence fence = VK_NULL_HANDLE;
    VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkResult result = VK_CALL(vkBeginCommandBuffer(cmd, &begin));
    if (result == VK_SUCCESS) {
        record(cmd);
        result = VK_CALL(vkEndCommandBuffer(cmd));
    }
    if (result == VK_SUCCESS)
        result = VK_CALL(vkCreateFence(device, &fence_info, nullptr, &fence));
    bool submitted = false;
    if (result == VK_SUCCESS) {
        VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
        cmd_info.commandBuffer = cmd;
        VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
        submit.commandBufferInfoCount = 1;
        submit.pCommandBufferInfos = &cmd_info;
        result = VK_CALL(vkQueueSubmit2(queue_, 1, &submit, fence));
        submitted = result == VK_SUCCESS;
    }
    if (result == VK_SUCCESS)
        result = VK_CALL(vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX));
    if (submitted && result != VK_SUCCESS)
        vkQueueWaitIdle(queue_); // the command buffer and fence must not be freed while pending
    vkDestroyFence(device, fence, nullptr);
    vkFreeCommandBuffers(device, one_shot_pool_.get(), 1, &cmd);
    VK_CHECK_RESULT(result, "submit_once");
}

std::optional<uint32_t> choose_memory_type(const VkPhysicalDeviceMemoryProperties& properties, uint32_t type_bits,
                                           VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred) {
    for (VkMemoryPropertyFlags wanted : {required | preferred, required}) {
        for (uint32_t i = 0; i < properties.memoryTypeCount; ++i) {
            if ((type_bits & (1u << i)) && (properties.memoryTypes[i].propertyFlags & wanted) == wanted)
                return i;
        }
    }
    return std::nullopt;
}

VkDeviceMemory Context::allocate_memory(const VkMemoryRequirements& requirements, VkMemoryPropertyFlags flags,
                                        VkMemoryPropertyFlags preferred, uint32_t* type_index) const {
    if (memory_budget_ && memory_in_use_ + requirements.size > memory_budget_)
        throw VulkanError("out of device memory: " + std::to_string(requirements.size) +
                              " more bytes would exceed the " + "memory budget of " +
                              std::to_string(memory_budget_ >> 20) + " MiB",
                          VK_ERROR_OUT_OF_DEVICE_MEMORY);
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = requirements.size;
    std::optional<uint32_t> type =
        choose_memory_type(memory_properties, requirements.memoryTypeBits, flags, preferred);
    if (!type)
        throw VulkanError("no Vulkan memory type with the required properties", VK_ERROR_OUT_OF_DEVICE_MEMORY);
    info.memoryTypeIndex = *type;
    if (type_index)
        *type_index = info.memoryTypeIndex;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VK_CHECK(vkAllocateMemory(device(), &info, nullptr, &memory));
    memory_in_use_ += requirements.size;
    return memory;
}

void Context::free_memory(VkDeviceMemory memory, VkDeviceSize size) const {
    if (memory == VK_NULL_HANDLE)
        return;
    vkFreeMemory(device(), memory, nullptr); // unmaps implicitly
    memory_in_use_ -= size;
}

} // namespace vk
