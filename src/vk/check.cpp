#include "vk/check.h"

#include <filesystem>

namespace vk {

const char* result_name(VkResult result) {
    switch (result) {
#define VKPHONG_RESULT(name)                                                                                 \
    case name:                                                                                               \
        return #name;
        VKPHONG_RESULT(VK_SUCCESS)
        VKPHONG_RESULT(VK_NOT_READY)
        VKPHONG_RESULT(VK_TIMEOUT)
        VKPHONG_RESULT(VK_INCOMPLETE)
        VKPHONG_RESULT(VK_SUBOPTIMAL_KHR)
        VKPHONG_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
        VKPHONG_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        VKPHONG_RESULT(VK_ERROR_INITIALIZATION_FAILED)
        VKPHONG_RESULT(VK_ERROR_DEVICE_LOST)
        VKPHONG_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
        VKPHONG_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
        VKPHONG_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
        VKPHONG_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
        VKPHONG_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
        VKPHONG_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
        VKPHONG_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
        VKPHONG_RESULT(VK_ERROR_FRAGMENTED_POOL)
        VKPHONG_RESULT(VK_ERROR_OUT_OF_POOL_MEMORY)
        VKPHONG_RESULT(VK_ERROR_SURFACE_LOST_KHR)
        VKPHONG_RESULT(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
        VKPHONG_RESULT(VK_ERROR_OUT_OF_DATE_KHR)
#undef VKPHONG_RESULT
    default:
        return "VK_ERROR_UNKNOWN";
    }
}

void throw_vk_error(VkResult result, const char* call, const char* file, int line) {
    std::string where = std::filesystem::path(file).filename().string() + ":" + std::to_string(line);
    std::string hint;
    if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
        hint = " (out of memory: try a smaller --size or model)";
    else if (result == VK_ERROR_DEVICE_LOST)
        hint = " (the GPU device was lost)";
    throw VulkanError(std::string("Vulkan call failed: ") + call + " returned " + result_name(result) + hint +
                          " at " + where,
                      result);
}

} // namespace vk
