// Which physical device vkphong uses, and why not the others. The decision is made on plain
// descriptions of the devices, without a Vulkan call, so that tests can feed it fake devices;
// vk::Context fills the descriptions in from the driver.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace vk {

inline constexpr const char* NO_DEVICE_HINT =
    "install a Vulkan 1.3 driver (for the CPU driver lavapipe: apt-get install mesa-vulkan-drivers)";

struct QueueFamilyDescription {
    bool graphics = false;
    bool present = false; // can present to the window's surface (only asked when there is one)
};

struct DeviceDescription {
    std::string name;
    VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
    uint32_t api_version = 0;
    bool dynamic_rendering = false; // Vulkan 1.3 features; false when api_version is older
    bool synchronization2 = false;
    bool swapchain = false; // VK_KHR_swapchain is among the device extensions
    std::vector<QueueFamilyDescription> queue_families;
};

struct DeviceNeeds {
    bool swapchain = false; // the viewer presents
    bool present = false;   // a window surface exists: the graphics queue must present to it
};

struct DeviceChoice {
    std::string error; // empty when a device was chosen; otherwise the message for the user
    size_t index = 0;  // into the descriptions
    uint32_t queue_family = 0;
    std::string why;     // e.g. "selected by --device 1"
    std::string listing; // one line per device, "  [i] NAME (TYPE)[: unusable, REASON]\n"
};

// With an empty selector the usable device of the most preferred type wins (discrete > integrated
// > virtual > CPU; the first of equals); otherwise the first usable device whose index is the
// selector or whose name contains it, ignoring case.
DeviceChoice choose_device(const std::vector<DeviceDescription>& devices, const DeviceNeeds& needs,
                           const std::string& selector);

} // namespace vk
