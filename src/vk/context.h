// The Vulkan instance, debug messenger, chosen physical device, logical device and its graphics
// queue. Everything else in vkphong is created from a Context and destroyed before it.
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/format_choice.h"
#include "vk/owned.h"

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

// The first memory type allowed by `type_bits` with all of `required` and all of `preferred`,
// else the first with all of `required`; empty when none has `required`.
std::optional<uint32_t> choose_memory_type(const VkPhysicalDeviceMemoryProperties& properties, uint32_t type_bits,
                                           VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred = 0);

// Throws VulkanError when no usable device exists (with what to install) or a call fails; what
// was created until then is destroyed, in reverse order.
class Context {
public:
    explicit Context(const ContextOptions& options);
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    VkInstance instance() const { return instance_.get(); }
    VkSurfaceKHR surface() const { return surface_.handle; } // only when options.create_surface was given
    VkPhysicalDevice physical_device() const { return physical_device_; }
    VkDevice device() const { return device_.get(); }
    uint32_t queue_family() const { return queue_family_; }
    VkQueue queue() const { return queue_; }

    VkPhysicalDeviceProperties properties{};
    VkPhysicalDeviceMemoryProperties memory_properties{};
    std::string driver_info; // e.g. "Mesa 22.3.6 (LLVM 15.0.6)"
    // The devices found, the one chosen and why (what options.verbose prints): kept for callers
    // that make the context on another thread and print it in their own order.
    std::string device_report;
    bool pipeline_statistics = false; // the pipelineStatisticsQuery feature is on (bench uses it)
    DepthFormats depth_formats;       // what the device can render depth and shadow maps in

    // Records commands with `record`, submits them and waits for completion.
    void submit_once(const std::function<void(VkCommandBuffer)>& record) const;

    // Allocates memory for `requirements` within the memory budget, of the type
    // choose_memory_type picks; throws VulkanError.
    VkDeviceMemory allocate_memory(const VkMemoryRequirements& requirements, VkMemoryPropertyFlags flags,
                                   VkMemoryPropertyFlags preferred = 0, uint32_t* type_index = nullptr) const;
    void free_memory(VkDeviceMemory memory, VkDeviceSize size) const;

private:
    void create_instance(const ContextOptions& options);
    void choose_physical_device(const ContextOptions& options);
    void create_device(const ContextOptions& options);

    struct DestroyInstance {
        void operator()(VkInstance instance) const { vkDestroyInstance(instance, nullptr); }
    };
    struct DestroyDevice { // waits for the device first: nothing may be destroyed while in use
        void operator()(VkDevice device) const {
            vkDeviceWaitIdle(device);
            vkDestroyDevice(device, nullptr);
        }
    };
    // A handle made from the instance, with the function that destroys it (the messenger's is
    // looked up at run time).
    template <typename Handle>
    struct InstanceChild {
        VkInstance instance = VK_NULL_HANDLE;
        Handle handle = VK_NULL_HANDLE;
        void (*destroy)(VkInstance, Handle, const VkAllocationCallbacks*) = nullptr;
        InstanceChild() = default;
        InstanceChild(const InstanceChild&) = delete;
        InstanceChild& operator=(const InstanceChild&) = delete;
        ~InstanceChild() {
            if (handle != VK_NULL_HANDLE)
                destroy(instance, handle, nullptr);
        }
    };

    // In the order of creation, so that they are destroyed in reverse.
    std::unique_ptr<VkInstance_T, DestroyInstance> instance_;
    InstanceChild<VkDebugUtilsMessengerEXT> messenger_;
    InstanceChild<VkSurfaceKHR> surface_;
    VkPhysicalDevice physical_device_ = VK_NULL_HANDLE; // owned by the instance
    uint32_t queue_family_ = 0;
    std::unique_ptr<VkDevice_T, DestroyDevice> device_;
    VkQueue queue_ = VK_NULL_HANDLE; // owned by the device
    OwnedCommandPool one_shot_pool_;
    uint64_t memory_budget_ = 0;
    mutable std::atomic<uint64_t> memory_in_use_{0};

    static VKAPI_ATTR VkBool32 VKAPI_CALL on_debug_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                           VkDebugUtilsMessageTypeFlagsEXT types,
                                                           const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                           void* user);
};

} // namespace vk
