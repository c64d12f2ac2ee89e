#include "vk/device_choice.h"

#include <algorithm>
#include <cctype>
#include <optional>

namespace vk {
namespace {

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

struct Verdict {
    std::string unusable_reason; // empty when usable
    uint32_t queue_family = 0;
};

// The first requirement the device misses, checked in the order a user would fix them.
Verdict judge(const DeviceDescription& device, const DeviceNeeds& needs) {
    if (device.api_version < VK_API_VERSION_1_3)
        return {"supports only Vulkan " + std::to_string(VK_API_VERSION_MAJOR(device.api_version)) + "." +
                std::to_string(VK_API_VERSION_MINOR(device.api_version))};
    if (!device.dynamic_rendering || !device.synchronization2)
        return {"lacks dynamic rendering or synchronization2"};
    if (needs.swapchain && !device.swapchain)
        return {"has no VK_KHR_swapchain"};
    bool graphics = false;
    for (uint32_t i = 0; i < device.queue_families.size(); ++i) {
        const QueueFamilyDescription& family = device.queue_families[i];
        if (family.graphics && (!needs.present || family.present))
            return {"", i};
        graphics = graphics || family.graphics;
    }
    return {graphics ? "has no graphics queue that can present to the window" : "has no graphics queue"};
}

} // namespace

DeviceChoice choose_device(const std::vector<DeviceDescription>& devices, const DeviceNeeds& needs,
                           const std::string& selector) {
    DeviceChoice choice;
    std::vector<Verdict> verdicts;
    for (size_t i = 0; i < devices.size(); ++i) {
        verdicts.push_back(judge(devices[i], needs));
        const std::string& reason = verdicts.back().unusable_reason;
        choice.listing += "  [" + std::to_string(i) + "] " + devices[i].name + " (" +
                          type_name(devices[i].type) + ")" + (reason.empty() ? "" : ": unusable, " + reason) +
                          "\n";
    }

    std::optional<size_t> chosen;
    if (!selector.empty()) {
        bool is_index =
            std::all_of(selector.begin(), selector.end(), [](unsigned char c) { return std::isdigit(c); });
        for (size_t i = 0; i < devices.size() && !chosen; ++i) {
            bool matches = is_index
                               ? std::to_string(i) == selector
                               : lowercase(devices[i].name).find(lowercase(selector)) != std::string::npos;
            if (matches && verdicts[i].unusable_reason.empty())
                chosen = i;
        }
        if (!chosen) {
            choice.error = "--device " + selector + ": no usable device matches; devices:\n" + choice.listing;
            return choice;
        }
        choice.why = "selected by --device " + selector;
    } else {
        for (size_t i = 0; i < devices.size(); ++i) {
            if (verdicts[i].unusable_reason.empty() &&
                (!chosen || type_rank(devices[i].type) > type_rank(devices[*chosen].type)))
                chosen = i;
        }
        if (!chosen) {
            choice.error = std::string("no usable Vulkan 1.3 device; ") + NO_DEVICE_HINT + "; devices:\n" +
                           choice.listing;
            return choice;
        }
        choice.why = std::string("preferred type ") + type_name(devices[*chosen].type) +
                     " (discrete > integrated > virtual > CPU)";
    }
    choice.index = *chosen;
    choice.queue_family = verdicts[*chosen].queue_family;
    return choice;
}

} // namespace vk
