// The Vulkan instance, debug messenger, chosen physical device, logical device and its graphics
// queue. Everything else in vkphong is created from a Context and destroyed before it.
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace vk {

struct ContextOptions {
    bool validation = false;     // Khronos validation layer, synchronization validation included
    std::string device_selector; // --device: index, or a case-insensitive substring of the name
    bool verbose = false;        // say which device was chosen and why
    std::vector<const char*> instance_extensions; // e.g. what GLFW needs for a surface
    bool need_swapchain = false;                  // require VK_KHR_swapchain on the device
    // Optional: the device must be able to present to this surface, created once the instance
    // exists (the viewer's GLFW window). Returns VK_NULL_HANDLE on failure.
    std::function<VkSurfaceKHR(VkInstance)> create_surface;
    // Counts validation messages of severity warning or error. Owned by the caller because the
    // layer still reports while the device and instance are destroyed.
    std::atomic<uint32_t>* validation_messages = nullptr;
    // Device memory vkphong may hold at once (--memory-budget), 0 for no limit. An allocation
    // beyond it fails as the driver's VK_ERROR_OUT_OF_DEVICE_MEMORY would.
    uint64_t memory_budget = 0;
};

// Throws VulkanError when no usable device exists (with what to install) or a call fails.
class Context {
public:
    explicit Context(const ContextOptions& options);
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    VkInstance instance = VK_NULL_HANDLE;
    VkSurfaceKHR surface = VK_NULL_HANDLE; // only when options.create_surface was given
    VkPhysicalDevice physical_device = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties{};
    VkPhysicalDeviceMemoryProperties memory_properties{};
    std::string driver_info; // e.g. "Mesa 22.3.6 (LLVM 15.0.6)"
    VkDevice device = VK_NULL_HANDLE;
    uint32_t queue_family = 0;
    VkQueue queue = VK_NULL_HANDLE;
    bool pipeline_statistics = false; // the pipelineStatisticsQuery feature is on (bench uses it)

    // Records commands with `record`, submits them and waits for completion.
    void submit_once(const std::function<void(VkCommandBuffer)>& record) const;

    // Index of a memory type allowed by `type_bits` with all of `flags`; throws if none.
    uint32_t find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags flags) const;

    // Allocates memory for `requirements` within the memory budget; throws VulkanError.
    VkDeviceMemory allocate_memory(const VkMemoryRequirements& requirements,
                                   VkMemoryPropertyFlags flags) const;
    void free_memory(VkDeviceMemory memory, VkDeviceSize size) const;

private:
    void create_instance(const ContextOptions& options);
    void choose_physical_device(const ContextOptions& options);
    void create_device(const ContextOptions& options);

    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkCommandPool one_shot_pool_ = VK_NULL_HANDLE;
    uint64_t memory_budget_ = 0;
    mutable std::atomic<uint64_t> memory_in_use_{0};

    static VKAPI_ATTR VkBool32 VKAPI_CALL on_debug_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                           VkDebugUtilsMessageTypeFlagsEXT types,
                                                           const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                           void* user);
};

} // namespace vk
