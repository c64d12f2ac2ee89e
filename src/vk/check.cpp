#include "vk/check.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>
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
        VKPHONG_RESULT(VK_ERROR_UNKNOWN)
        VKPHONG_RESULT(VK_ERROR_FRAGMENTATION)
        VKPHONG_RESULT(VK_ERROR_INVALID_EXTERNAL_HANDLE)
        VKPHONG_RESULT(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
        VKPHONG_RESULT(VK_ERROR_INCOMPATIBLE_DISPLAY_KHR)
        VKPHONG_RESULT(VK_ERROR_VALIDATION_FAILED_EXT)
        VKPHONG_RESULT(VK_ERROR_INVALID_SHADER_NV)
        VKPHONG_RESULT(VK_ERROR_INVALID_DRM_FORMAT_MODIFIER_PLANE_LAYOUT_EXT)
        VKPHONG_RESULT(VK_ERROR_NOT_PERMITTED_KHR)
        VKPHONG_RESULT(VK_ERROR_FULL_SCREEN_EXCLUSIVE_MODE_LOST_EXT)
        VKPHONG_RESULT(VK_ERROR_COMPRESSION_EXHAUSTED_EXT)
        VKPHONG_RESULT(VK_ERROR_IMAGE_USAGE_NOT_SUPPORTED_KHR)
        VKPHONG_RESULT(VK_ERROR_VIDEO_PICTURE_LAYOUT_NOT_SUPPORTED_KHR)
        VKPHONG_RESULT(VK_ERROR_VIDEO_PROFILE_OPERATION_NOT_SUPPORTED_KHR)
        VKPHONG_RESULT(VK_ERROR_VIDEO_PROFILE_FORMAT_NOT_SUPPORTED_KHR)
        VKPHONG_RESULT(VK_ERROR_VIDEO_PROFILE_CODEC_NOT_SUPPORTED_KHR)
        VKPHONG_RESULT(VK_ERROR_VIDEO_STD_VERSION_NOT_SUPPORTED_KHR)
        VKPHONG_RESULT(VK_THREAD_IDLE_KHR)
        VKPHONG_RESULT(VK_THREAD_DONE_KHR)
        VKPHONG_RESULT(VK_OPERATION_DEFERRED_KHR)
        VKPHONG_RESULT(VK_OPERATION_NOT_DEFERRED_KHR)
        VKPHONG_RESULT(VK_PIPELINE_COMPILE_REQUIRED)
        VKPHONG_RESULT(VK_EVENT_SET)
        VKPHONG_RESULT(VK_EVENT_RESET)
#undef VKPHONG_RESULT
    default:
        break;
    }
    // A code newer than these headers' names: still say which one it was.
    static thread_local std::string unnamed;
    unnamed = "VkResult " + std::to_string(static_cast<int>(result));
    return unnamed.c_str();
}

namespace {

// 0: no fault injection. Read once; the tests set it per process.
uint64_t failing_call() {
    static const uint64_t n = [] {
        const char* text = std::getenv("VKPHONG_FAIL_VK_CALL");
        return text ? std::strtoull(text, nullptr, 10) : 0;
    }();
    return n;
}

std::atomic<uint64_t> calls_made{0};
std::atomic<bool> failure_injected{false};

} // namespace

bool inject_failure() {
    uint64_t n = failing_call();
    if (n == 0 || calls_made.fetch_add(1, std::memory_order_relaxed) + 1 != n)
        return false;
    failure_injected = true;
    // Tells the test that drives the hook that this run reached call N (some failures are
    // recovered from, so the exit code alone does not say).
    std::fprintf(stderr, "fault injection: failing Vulkan call %llu\n", static_cast<unsigned long long>(n));
    return true;
}

void throw_vk_error(VkResult result, const char* call, const char* file, int line) {
    std::string where = std::filesystem::path(file).filename().string() + ":" + std::to_string(line);
    std::string hint;
    if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
        hint = " (out of memory: try a smaller --size or model)";
    else if (result == VK_ERROR_DEVICE_LOST)
        hint = " (the GPU device was lost)";
    if (failure_injected.exchange(false))
        hint += " (injected by VKPHONG_FAIL_VK_CALL=" + std::to_string(failing_call()) + ")";
    throw VulkanError(std::string("Vulkan call failed: ") + call + " returned " + result_name(result) + hint +
                          " at " + where,
                      result);
}

} // namespace vk
