// Vulkan failures. VK_CHECK is active in every build: it names the call, the file and line and
// the VkResult, and throws vk::VulkanError, which the front end turns into exit code 4.
#pragma once
#include <stdexcept>
#include <string>

#include <vulkan/vulkan.h>

namespace vk {

class VulkanError : public std::runtime_error {
public:
    VulkanError(const std::string& message, VkResult result) : std::runtime_error(message), result(result) {}
    VkResult result;
};

const char* result_name(VkResult result);

[[noreturn]] void throw_vk_error(VkResult result, const char* call, const char* file, int line);

} // namespace vk

#define VK_CHECK(call)                                                                                       \
    do {                                                                                                     \
        VkResult vk_check_result_ = (call);                                                                  \
        if (vk_check_result_ != VK_SUCCESS)                                                                  \
            ::vk::throw_vk_error(vk_check_result_, #call, __FILE__, __LINE__);                               \
    } while (0)
